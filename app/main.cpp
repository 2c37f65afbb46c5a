// main.cpp — `sds920`: one executable, one subcommand per job (commands.h).
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "render/pictures.h"

namespace sds::app {
int& exit_status() {
  static int status = 0;
  return status;
}
}  // namespace sds::app

int main(int argc, char** argv) {
  CLI::App app{"sds920 — an SDS 920 emulator and FORTRAN II system for the 1965 gasifier run"};
  app.require_subcommand(1);
  app.fallthrough();  // --data, --shared after the subcommand too
  app.add_option("--data", "where listings/ and fortran/runtime/ are (default: $SDS920_DATA, else "
                           "../share/sds920 beside the executable)")
      ->each([](const std::string& v) { sds::app::set_data_option(v); });
  app.add_option("--shared", "the project's ../shared folder: original SDS software, SIMH scripts "
                             "(default: $SDS920_SHARED, else ../shared beside the source tree of a build)")
      ->each([](const std::string& v) { sds::app::set_shared_option(v); });
  sds::render::install_pictures();  // `att plot`, `att scope`: the D-A converter's pictures
  sds::app::add_reproduce_command(app);
  sds::app::add_figures_command(app);
  sds::app::add_timing_probe_command(app);
  sds::app::add_go_command(app);
  sds::app::add_sim_command(app);
  sds::app::add_operate_command(app);
  sds::app::add_bench_command(app);
  sds::app::add_demo_command(app);
  sds::app::add_model_command(app);
  sds::app::add_asm_command(app);
  sds::app::add_link_command(app);
  sds::app::add_disasm_command(app);
  sds::app::add_run_command(app);
  sds::app::add_fortran_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const sds::app::DataError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return sds::app::exit_status();
}
