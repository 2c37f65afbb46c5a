// main.cpp — `sds920`: one executable, one subcommand per job (commands.h).
//
// SIGINT and SIGTERM are the host's stop request (emulator/host_stop.h): the run in
// progress stops, every output is completed up to that moment, and the command exits
// with 128 + the signal. A second one of the same signal ends the process at once. A
// usage error (an unknown option, a missing argument) exits 1, --help and --version 0.
// Standard output is an output file like the others: a command whose stdout could not
// be written (a full disk, /dev/full) says so and exits 1.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "emulator/host_stop.h"
#include "render/pictures.h"

namespace sds::app {
int& exit_status() {
  static int status = 0;
  return status;
}
}  // namespace sds::app

namespace {
extern "C" void on_stop_signal(int sig) {
  if (sds::host_stop_signal() == sig) {  // the second one: the user means it
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  sds::request_host_stop(sig);
}

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sds920 — an SDS 920 emulator and FORTRAN II system for the 1965 gasifier run"};
  app.set_version_flag("--version", "sds920 " SDS920_VERSION);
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
  install_stop_signals();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a usage error (an unknown option, a missing or bad
    // argument, in any subcommand) exits 1 with CLI11's message on standard error, not
    // with CLI11's own codes (105, 106, 109, ...).
    return app.exit(e) == static_cast<int>(CLI::ExitCodes::Success) ? 0 : 1;
  } catch (const sds::app::DataError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
  if (const int sig = sds::host_stop_signal()) {
    std::cerr << "sds920: stopped by " << (sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a stop request")
              << "; what was produced until then is written\n";
    return 128 + sig;
  }
  errno = 0;
  std::cout.flush();
  const bool lost = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (lost && sds::app::exit_status() == 0) {  // (a failed command has said why already)
    std::cerr << "sds920: standard output: cannot write (" << (errno ? std::strerror(errno) : "write failed") << ")\n";
    return 1;
  }
  return sds::app::exit_status();
}
