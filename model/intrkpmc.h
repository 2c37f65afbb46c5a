// intrkpmc.h — SUBROUTINE INTRKPMC(M,JB,JC,JD) of the memo (Appendix C, Fig. 17): the
// double integration y'' = ACCEL of §4.2, three Runge-Kutta-Gill steps, then the
// predictor (4.1), modifier (4.2), corrector (4.3), error term (4.4) and the velocity
// formula (4.5). M is the restart index: M=1 restarts (the caller sets it at every
// breakpoint and step change), 2 and 3 continue R-K, 4 is the first PMC step, 5 the rest.
//
// Example:
//   Intrkpmc<double> k;  int M = 1;  double X=0, Y1=1, Y2=0, Z1=0, Z2=0, H=1e-3;
//   auto acc = [&] { return -Y1; };          // ACCEL reads Y(1), Y(2) from COMMON
//   for (int i = 0; i < 1000; ++i) k.step(M, X, Y1, Y2, Z1, Z2, H, acc);
//   // Y1 ≈ cos(1), X == 1
//
// Transcription choices (gasifier-notes): all locals are static (they persist between
// calls, A6); Q needs no initial value because B(1)=0 clears Gill's q; X=X+L*H/2. is
// FLOAT(L)*H/2. (A7); the velocity formula divides by 22.5 as listed (A8), and
// U(5)=U(5)+PC/18. is kept. Each expression is evaluated in the order the compiled code
// evaluates it (the original compiler's order, `sds920 fortran listings/intrkpmc.f`:
// the terms of a sum from the right, a product's parenthesised factor first, a
// subtraction from a computed term as the negated reverse difference), so that the
// 39-bit number type rounds where the SDS did; the comment at each gives the listing's
// form. The double instantiation keeps the listing's association (kListingOrder).
//
// Known inaccuracies: none against the listing; note that the listing's velocity at the
// R-K steps is Gill's, and at PMC steps it is formula (4.5) from four steps back.
#pragma once

#include <type_traits>

#include "model/number.h"

namespace sds::model {

template <class T>
class Intrkpmc {
 public:
  using Ops = NumberOps<T>;
  // double keeps the listing's association (its published figures, docs/MODEL.md);
  // where only the sign form differs, both are the same in IEEE arithmetic.
  static constexpr bool kListingOrder = std::is_same_v<T, double>;

  // One call of INTRKPMC. The variables are the caller's COMMON cells (Y(1)=C(8),
  // Y(2)=C(9), Z(1)=C(10), Z(2)=C(11), X=C(7), H=C(26)); accel() is FUNCTION ACCEL,
  // which reads Y(1)/Y(2) through those same cells.
  template <class Accel>
  void step(int& M, T& X, T& Y1, T& Y2, T& Z1, T& Z2, const T& H, Accel&& accel) {
    T* Y[3] = {nullptr, &Y1, &Y2};
    T* Z[3] = {nullptr, &Z1, &Z2};
    const T h = H;
    if (M == 1) {  // 100
      U[4] = Y1;
      V[4] = Y2;
      Z1 = Y2;
      Z2 = accel();
      W[4] = Z2;
    }
    if (M <= 3) {  // 101: one Runge-Kutta-Gill step
      int L = 1;
      for (int J = 1; J <= 4; ++J) {
        if (J > 1) {  // 103
          Z1 = Y2;
          Z2 = accel();
        }
        for (int I = 1; I <= 2; ++I) {  // 102..104
          // T=A(J)*(Z(I)-B(J)*Q(I)) as -(A(J)*(B(J)*Q(I)-Z(I)))
          T t = -(A[J] * (B[J] * Q[I] - *Z[I]));
          *Y[I] = h * t + *Y[I];
          // Q(I)=B(J)*Q(I)+3.*T-D(J)*Z(I) as B(J)*Q(I)+(3.*T-D(J)*Z(I))
          Q[I] = kListingOrder ? B[J] * Q[I] + k3 * t - D[J] * *Z[I] : B[J] * Q[I] + (k3 * t - D[J] * *Z[I]);
        }
        X = Ops::from_int(L) * h / k2 + X;  // X=X+L*H/2.: FLOAT(L)*H/2.+X
        L = L - 1 < 0 ? -(L - 1) : L - 1;                       // L=IABS(L-1)
      }
      Z1 = Y2;
      Z2 = accel();
      U[5] = Y1;
      V[5] = Y2;
      W[5] = Z2;
      M = M + 1;
    } else {
      if (M == 4) {  // 200: first PMC step, error term from the unmodified predictor
        X = X + h;
        T pn = predictor(h);
        Y1 = pn;
        W[5] = accel();
        U[5] = corrector(h);
        PC = pn - U[5];
        M = 5;
      } else {  // 201
        X = X + h;
      }
      // 270: predictor (4.1), modifier (4.2), corrector (4.3), error (4.4)
      T pn = predictor(h);
      Y1 = -(PC * k17 / k18 - pn);  // Y(1)=PN-PC*17./18.
      W[5] = accel();
      U[5] = corrector(h);
      PC = pn - U[5];
      U[5] = PC / k18 + U[5];
      Y1 = U[5];
      // (4.5) velocity, 7th order, from four steps back:
      // V(5)=V(1)+H*(7.*(W(5)+W(1))+32.*(W(4)+W(2))+12.*W(3))/22.5 as
      // (7.*(W(5)+W(1))+(32.*(W(4)+W(2))+12.*W(3)))*H/22.5+V(1)
      V[5] = kListingOrder ? V[1] + h * (k7 * (W[5] + W[1]) + k32 * (W[4] + W[2]) + k12 * W[3]) / k225
                           : (k7 * (W[5] + W[1]) + (k32 * (W[4] + W[2]) + k12 * W[3])) * h / k225 + V[1];
      Y2 = V[5];
      W[5] = accel();
      Z2 = W[5];
    }
    for (int I = 1; I <= 4; ++I) {  // 250
      U[I] = U[I + 1];
      V[I] = V[I + 1];
      W[I] = W[I + 1];
    }
  }

  // The predictor-corrector error term of the last step (local PC, A6).
  const T& error_term() const { return PC; }

 private:
  // (4.1) PN=U(4)+U(2)-U(1)+H*H*1.25*(W(4)+0.4*W(3)+W(2)) as
  // (0.4*W(3)+W(2)+W(4))*1.25*H*H-U(1)+U(2)+U(4)
  T predictor(const T& h) const {
    if (kListingOrder) return U[4] + U[2] - U[1] + h * h * k125 * (W[4] + k04 * W[3] + W[2]);
    return (k04 * W[3] + W[2] + W[4]) * k125 * h * h - U[1] + U[2] + U[4];
  }
  // (4.3) U(5)=2.*U(4)-U(3)+H*H*(W(5)+10.*W(4)+W(3))/12. as
  // 2.*U(4)+((10.*W(4)+W(3)+W(5))*H*H/12.-U(3))
  T corrector(const T& h) const {
    if (kListingOrder) return k2 * U[4] - U[3] + h * h * (W[5] + k10 * W[4] + W[3]) / k12;
    return k2 * U[4] + ((k10 * W[4] + W[3] + W[5]) * h * h / k12 - U[3]);
  }

  // Gill's coefficients, set by the main program (memo App. B, A(I), B(I), D(I)).
  T A[5] = {T(0), Ops::lit(0.5), Ops::lit(0.292893219), Ops::lit(1.707106781), Ops::lit(.1666666666667)};
  T B[5] = {T(0), Ops::lit(0.), Ops::lit(1.), Ops::lit(1.), Ops::lit(2.)};
  T D[5] = {T(0), Ops::lit(0.5), Ops::lit(.292893219), Ops::lit(1.707106781), Ops::lit(0.5)};
  T U[6] = {}, V[6] = {}, W[6] = {}, Q[3] = {};
  T PC = T(0);
  T k2 = Ops::lit(2.), k3 = Ops::lit(3.), k04 = Ops::lit(0.4), k125 = Ops::lit(1.25), k10 = Ops::lit(10.),
          k12 = Ops::lit(12.), k17 = Ops::lit(17.), k18 = Ops::lit(18.), k7 = Ops::lit(7.), k32 = Ops::lit(32.),
          k225 = Ops::lit(22.5);
};

}  // namespace sds::model
