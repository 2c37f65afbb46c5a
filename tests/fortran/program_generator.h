// program_generator.h — random FORTRAN II programs in the language the original Digitek
// compiler accepts, to compare our compiler's decks with its decks (digitek_diff_test).
//
//   ProgramGenerator g(1965);
//   std::string deck = g.program();   // a main program, sometimes a SUBROUTINE or FUNCTION
//   // "      DIMENSION A(4),KB(2,3)\n      COMMON X,C\n ... \n      END\n      SUBROUTINE ..."
//
// Each program uses, at random: arithmetic of both modes and mixed (+ - * / **, unary
// minus, parentheses, constants of every form), scalars, elements with constant, simple
// and computed subscripts of 1-3 dimensions, library and statement functions, FUNCTION
// and SUBROUTINE subprograms with scalar and array dummies, DO nests with unit and other
// steps, GO TO, computed and assigned GO TO, arithmetic IF, IF SENSE SWITCH/LIGHT, SENSE
// LIGHT, PAUSE, STOP, CALL, COMMON, EQUIVALENCE, DIMENSION, and I/O statements with
// lists (implied DO, whole arrays) and FORMATs of every kind (I F E A H $...$ X / P,
// repeat counts, groups, continuation cards). Every label used is defined, DO ranges nest
// and end on an executable statement, names are typed by their first letter and never
// reused for another kind. The programs need not run; they must compile.
#pragma once

#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace sds::fortran::test {

class ProgramGenerator {
 public:
  explicit ProgramGenerator(std::uint64_t seed) : rng_(seed) {}
  std::string program();  // one main program and 0-2 subprograms, each ended by END

 private:
  struct Var {
    std::string name;
    bool real = false;
    std::vector<int> dims;  // empty: scalar
    bool common = false, dummy = false;
  };
  struct Unit {
    enum class Kind { Main, Subroutine, Function } kind = Kind::Main;
    std::string name;
    std::vector<Var> vars;
    std::vector<std::string> params;
    std::vector<std::pair<std::string, int>> stmt_funcs;  // name, arity
    std::vector<std::string> lines;                      // cards
    std::set<std::string> names;
    int next_label = 10;
    std::vector<int> formats;  // labels of the FORMATs written (after the code)
    std::set<int> labels_defined;
    bool real_function = false;
  };
  struct Callee {
    std::string name;
    bool function = false, real = false;
    std::vector<bool> array_param;  // per dummy: an array (passed whole or an element)
  };

  std::mt19937_64 rng_;
  Unit* u_ = nullptr;
  std::vector<Callee> callees_;  // the subprograms of this deck
  int depth_ = 0;

  int pick(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }
  bool chance(int percent) { return pick(100) < percent; }

  std::string fresh_name(bool real, int len = 0);
  const Var* any_var(bool real, bool scalar, bool array);
  std::string int_const();
  std::string real_const();
  std::string int_expr(int depth);
  std::string real_expr(int depth);
  std::string operand(bool real, int depth);
  std::string element(const Var& v, int depth);
  std::string subscript(int bound, int depth);
  std::string target(bool& real);
  std::string io_list(bool input);
  std::string format_text();
  void card(const std::string& text, int label = 0);
  void statement_block(int count, std::vector<int>& pending_jumps, int loop_depth);
  void declarations();
  void unit(Unit& u);
};

}  // namespace sds::fortran::test
