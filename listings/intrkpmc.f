C     SUBROUTINE INTRKPMC - DOUBLE INTEGRATION OF THE ACCELERATION
C     (MEMO APPENDIX C, SECTION 4.2, FIGURE 17). RUNGE-KUTTA-GILL
C     STARTER (M = 1,2,3), THEN PREDICTOR-MODIFIER-CORRECTOR (M = 4,5).
C     EXAMPLE - MAIN SETS M=1 AT A BREAKPOINT, CALL INTRKPMC(M,JB,JC,JD)
C     ADVANCES Y(1), Y(2), Z(2) AND X BY ONE STEP H AND COUNTS M UP.
C     KNOWN INACCURACIES - NONE IN THE TEXT, Q(20) KEPT AS PRINTED.
      SUBROUTINE INTRKPMC(M,JB,JC,JD)
      DIMENSION C(60),U(5),V(5),W(5),Y(2),Z(2),A(4),B(4),D(4),Q(20)
      COMMON C,A,B,D
      EQUIVALENCE (Y(1),C(8)),(Z(1),C(10)),(H,C(26)),(X,C(7))
      GO TO (100,101,101,200,201),M
  100 U(4)=Y(1)
      V(4)=Y(2)
      Z(1)=Y(2)
      Z(2)=ACCEL(JB,JC,JD)
      W(4)=Z(2)
  101 L=1
      DO 105 J=1,4
      IF(J-1)102,102,103
  103 Z(1)=Y(2)
      Z(2)=ACCEL(JB,JC,JD)
  102 DO 104 I=1,2
      T=A(J)*(Z(I)-B(J)*Q(I))
      Y(I)=Y(I)+H*T
  104 Q(I)=B(J)*Q(I)+3.*T-D(J)*Z(I)
      X=X+L*H/2.
  105 L=IABS(L-1)
      Z(1)=Y(2)
      Z(2)=ACCEL(JB,JC,JD)
      U(5)=Y(1)
      V(5)=Y(2)
      W(5)=Z(2)
      M=M+1
      GO TO 250
  200 X=X+H
      PN=U(4)+U(2)-U(1)+H*H*1.25*(W(4)+0.4*W(3)+W(2))
      Y(1)=PN
      W(5)=ACCEL(JB,JC,JD)
      U(5)=2.*U(4)-U(3)+H*H*(W(5)+10.*W(4)+W(3))/12.
      PC=PN-U(5)
      M=5
      GO TO 270
  201 X=X+H
  270 PN=U(4)+U(2)-U(1)+H*H*1.25*(W(4)+0.4*W(3)+W(2))
      Y(1)=PN-PC*17./18.
      W(5)=ACCEL(JB,JC,JD)
      U(5)=2.*U(4)-U(3)+H*H*(W(5)+10.*W(4)+W(3))/12.
      PC=PN-U(5)
      U(5)=U(5)+PC/18.
      Y(1)=U(5)
      V(5)=V(1)+H*(7.*(W(5)+W(1))+32.*(W(4)+W(2))+12.*W(3))/22.5
      Y(2)=V(5)
      W(5)=ACCEL(JB,JC,JD)
      Z(2)=W(5)
  250 DO 251 I=1,4
      U(I)=U(I+1)
      V(I)=V(I+1)
  251 W(I)=W(I+1)
      RETURN
      END
