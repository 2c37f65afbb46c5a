// The sds920 executable as a user runs it: limits on every run (issue 16 item 2), nothing
// lost at a halt, an error, SIGTERM, a full disk or a path that cannot be written (item
// 4), and `go`'s streams and options (issue 18 items 2 and 4).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
const std::string kSds920 = std::string(SDS_BINARY_DIR) + "/app/sds920";

struct Ran {
  int status = -1;  // exit status, or 128 + signal
  std::string out, err;
  double host_s = 0;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

fs::path dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("runs_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write(const fs::path& d, const std::string& name, const std::string& text) {
  std::ofstream(d / name) << text;
  return d / name;
}

// Runs sds920 with `args` in `cwd`; stdout to `out_path` (a file of the test's when
// empty). With `signal_when`, sends `sig` once the standard error contains that text.
Ran sds920(const fs::path& cwd, const std::vector<std::string>& args, const std::string& out_path = "",
           const std::string& signal_when = "", int sig = SIGTERM) {
  const fs::path o = out_path.empty() ? cwd / "stdout.txt" : fs::path(out_path);
  const fs::path e = cwd / "stderr.txt";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    const int fo = open(o.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = open(e.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fi = open("/dev/null", O_RDONLY);
    if (fo < 0 || fe < 0 || fi < 0) _exit(126);
    dup2(fo, 1), dup2(fe, 2), dup2(fi, 0);
    std::vector<char*> a{const_cast<char*>(kSds920.c_str())};
    for (const std::string& s : args) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  Ran r;
  int status = 0;
  bool signalled = signal_when.empty();
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > 300) kill(pid, SIGKILL);  // a hang is a failure, not a stuck test
    if (!signalled && slurp(e).find(signal_when) != std::string::npos) {
      kill(pid, sig);
      signalled = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  r.host_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (out_path.empty()) r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

const char* kHello =
    "      I = 3\n      TYPE 10, I\n   10 FORMAT($HELLO I=$I3)\n      PRINT 20, I\n"
    "   20 FORMAT(8H PRINTED I3)\n      TYPE 30\n   30 FORMAT($AFTER$)\n      STOP\n      END\n";

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = 0; (p = s.find(what, p)) != std::string::npos; p += what.size()) ++n;
  return n;
}

// ---------------------------------------------------------------------------- limits

TEST(RunsCli, MaxInstructionsNamesTheLimitAndWhereTheProgramWas) {
  const fs::path d = dir("max_instructions");
  write(d, "loop.f", "      I = 1\n    1 GO TO 1\n      END\n");
  Ran r = sds920(d, {"go", "loop.f", "--max-instructions", "100000"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("limit max-instructions (100000 instructions) reached at P "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(MAIN, statement 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("920 time "), std::string::npos) << r.err;
}

TEST(RunsCli, MaxSecondsIs920Time) {
  const fs::path d = dir("max_seconds");
  write(d, "loop.f", "    1 GO TO 1\n      END\n");
  Ran r = sds920(d, {"go", "loop.f", "--max-seconds", "2"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("limit max-seconds (2 s of 920 time) reached at P "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("920 time 2.0"), std::string::npos) << r.err;
}

TEST(RunsCli, ARunawayProgramStopsWithinAFewHostSecondsByDefault) {
  const fs::path d = dir("default_limit");
  write(d, "loop.f", "    1 GO TO 1\n      END\n");
  Ran r = sds920(d, {"go", "loop.f"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("limit max-"), std::string::npos) << r.err;
  EXPECT_LT(r.host_s, 60) << "the default limits let a runaway run long";
}

TEST(RunsCli, APauseInALoopMeetsTheRepeatLimit) {
  const fs::path d = dir("repeats");
  write(d, "pause.f", "    1 PAUSE 3\n      GO TO 1\n      END\n");
  Ran r = sds920(d, {"go", "pause.f"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("limit repeats 100"), std::string::npos) << r.err;
  // PAUSE numbered as the memo does (decimal), and not a million of them.
  EXPECT_GE(count(r.err, "PAUSE 3"), 100);
  EXPECT_LE(count(r.err, "PAUSE 3"), 102);
}

// `sim` runs a script under go's limits: the same defaults, the same message.
TEST(RunsCli, SimScriptHasGosLimits) {
  const fs::path d = dir("sim_limits");
  write(d, "loop.sim", "d 100 000100100\ngo 100\nex p\necho after the limit\ngo 100\n");  // 100: BRU 100
  Ran s = sds920(d, {"sim", "loop.sim", "--max-seconds", "2"});
  EXPECT_EQ(s.status, 1) << s.err;
  EXPECT_NE(s.err.find("sds920 sim: limit max-seconds (2 s of 920 time) reached at P 00100; 920 time 2.0"),
            std::string::npos) << s.err;
  EXPECT_NE(s.out.find("after the limit"), std::string::npos) << s.out;  // the script goes on; runs do not
  Ran i = sds920(d, {"sim", "loop.sim", "--max-instructions", "100000", "--max-seconds", "0"});
  EXPECT_EQ(i.status, 1) << i.err;
  EXPECT_NE(i.err.find("limit max-instructions (100000 instructions) reached at P 00100; 920 time 0.8"),
            std::string::npos) << i.err;
  EXPECT_NE(i.err.find("100000 instructions\n"), std::string::npos) << i.err;  // no run after the limit
  Ran def = sds920(d, {"sim", "loop.sim"});
  EXPECT_EQ(def.status, 1) << def.err;
  EXPECT_NE(def.err.find("limit max-instructions (1000000000 instructions)"), std::string::npos) << def.err;
  EXPECT_LT(def.host_s, 60) << "the default limits let a runaway run long";
  // A script that stops by itself is not touched by them.
  write(d, "halt.sim", "d 100 0\ngo 100\n");  // 100: HLT
  Ran h = sds920(d, {"sim", "halt.sim", "--max-instructions", "10"});
  EXPECT_EQ(h.status, 0) << h.err;
  EXPECT_EQ(h.err.find("limit"), std::string::npos) << h.err;
}

// ------------------------------------------------------------------- memory

// An input without an end (/dev/zero) or beyond its size limit is refused with the file,
// the limit's name and a non-zero exit, before it is held in memory (docs/LIMITS.md).
TEST(RunsCli, AnInputBeyondItsSizeLimitIsRefused) {
  const fs::path d = dir("input_limits");
  write(d, "hello.f", kHello);
  write(d, "acc.f", "      ACCEPT 10, X\n   10 FORMAT(F8.2)\n      STOP\n      END\n");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"fortran", "/dev/zero", "-o", "z.s"}, "/dev/zero: source larger than 4194304 bytes (the limit kMaxSourceBytes"},
      {{"asm", "/dev/zero", "-o", "z.rel"}, "/dev/zero: source larger than 4194304 bytes (the limit kMaxSourceBytes"},
      {{"link", "/dev/zero", "-o", "z.img"}, "larger than 16777216 bytes (the limit kMaxDeckBytes"},
      {{"disasm", "/dev/zero"}, "larger than 16777216 bytes (the limit kMaxDeckBytes"},
      {{"run", "/dev/zero"}, "larger than 16777216 bytes (the limit kMaxDeckBytes"},
      {{"go", "hello.f", "--cards", "/dev/zero"}, "/dev/zero: card deck larger than 16777216 bytes"},
      {{"go", "hello.f", "--tape-in", "/dev/zero"}, "/dev/zero: paper tape larger than 16777216 bytes"},
      {{"go", "acc.f", "--keyboard", "/dev/zero"}, "a keyboard line longer than 65536 characters (the limit kMaxLineBytes"},
      {{"sim", "/dev/zero"}, "/dev/zero:1: line longer than 65536 characters (the limit kMaxLineBytes"},
      {{"operate", "-p", "/dev/zero"}, "/dev/zero: operator procedure larger than 4194304 bytes"},
      {{"model", "odp", "--deck", "/dev/zero", "--cycles", "1"}, "/dev/zero: model deck larger than 4194304 bytes"},
  };
  for (const Case& c : cases) {
    Ran r = sds920(d, c.args);
    EXPECT_NE(r.status, 0) << c.args[0] << ' ' << c.args[1];
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args[0] << ' ' << c.args[1] << ": " << r.err;
  }
}

// A program that feeds the D-A converter for ever, with no run limits, stops at the
// samples (or the plotter's points) kept for the pictures, with the limit named and P.
TEST(RunsCli, TheDaConvertersMemoryIsBounded) {
  const fs::path d = dir("da_limits");
  write(d, "dac.s", "         IDENT DAC\nSTART    EOM   010074\n         POT   V\n         EOM   010076\n"
                    "         POT   V\n         BRU   START\nV        DATA  01000000\n         END   START\n");
  write(d, "pen.s", "         IDENT PEN\nSTART    EOM   014077\nLOOP     EOM   010071\n         POT   A\n"
                    "         EOM   010072\n         POT   A\n         EOM   010071\n         POT   B\n"
                    "         EOM   010072\n         POT   B\n         BRU   LOOP\nA        DATA  01000000\n"
                    "B        DATA  02000000\n         END   START\n");
  for (const char* u : {"dac", "pen"}) {
    const std::string s = std::string(u) + ".s", rel = std::string(u) + ".rel", img = std::string(u) + ".img";
    ASSERT_EQ(sds920(d, {"asm", s, "-o", rel}).status, 0) << u;
    ASSERT_EQ(sds920(d, {"link", rel, "-o", img, "--origin", "200"}).status, 0) << u;
  }
  Ran a = sds920(d, {"run", "dac.img", "--max-seconds", "0", "--max-instructions", "0"});
  EXPECT_EQ(a.status, 1);
  EXPECT_NE(a.out.find("DAC: 4000000 D-A samples kept in this run, the limit (kMaxDaSamples"), std::string::npos)
      << a.out;
  EXPECT_NE(a.out.find("P: 0020"), std::string::npos) << a.out;
  Ran p = sds920(d, {"run", "pen.img", "--max-seconds", "0", "--max-instructions", "0"});
  EXPECT_EQ(p.status, 1);
  EXPECT_NE(p.out.find("DAC: 1000000 points of ink on the plotter's paper, the limit (kMaxPlotPoints"),
            std::string::npos) << p.out;
}

// ------------------------------------------------------------------- go's streams

TEST(RunsCli, PrinterAndTypewriterShareStdoutInTheOrderPrinted) {
  const fs::path d = dir("order");
  write(d, "hello.f", kHello);
  Ran r = sds920(d, {"go", "hello.f"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto hello = r.out.find("HELLO I=  3"), printed = r.out.find("PRINTED  3"), after = r.out.find("AFTER");
  ASSERT_NE(hello, std::string::npos) << r.out;
  ASSERT_NE(printed, std::string::npos) << r.out;
  ASSERT_NE(after, std::string::npos) << r.out;
  EXPECT_LT(hello, printed);
  EXPECT_LT(printed, after);
  // The 920 time used, at the end.
  EXPECT_NE(r.err.find("[go: STOP; 920 time "), std::string::npos) << r.err;
}

TEST(RunsCli, KeyboardFileAnswersAccept) {
  const fs::path d = dir("keyboard");
  write(d, "acc.f", "      ACCEPT 10, X, Y\n   10 FORMAT(F8.2,F8.2)\n      Z = X + Y\n      TYPE 20, Z\n"
                    "   20 FORMAT($SUM $F8.2)\n      STOP\n      END\n");
  write(d, "keys.txt", "    2.50    4.00\n");
  Ran r = sds920(d, {"go", "acc.f", "--keyboard", "keys.txt"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("SUM     6.50"), std::string::npos) << r.out;
}

TEST(RunsCli, VersionAndAMistypedOption) {
  const fs::path d = dir("version");
  Ran v = sds920(d, {"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("sds920 ", 0), 0u) << v.out;
  write(d, "hello.f", kHello);
  Ran m = sds920(d, {"go", "hello.f", "--typewritr", "out.tty"});
  EXPECT_NE(m.status, 0);
  EXPECT_NE(m.err.find("--typewritr"), std::string::npos) << m.err;
}

// Every subcommand (and model's): an unknown option and a missing or bad argument exit 1
// with CLI11's message on standard error, not CLI11's codes (105, 106, 109...); --help
// exits 0.
TEST(RunsCli, UsageErrorsExitOneInEverySubcommand) {
  const fs::path d = dir("usage");
  const std::vector<std::vector<std::string>> commands = {
      {"asm"},   {"bench"}, {"demo"}, {"disasm"},   {"figures"}, {"fortran"},        {"go"},
      {"link"},  {"model"}, {"operate"}, {"reproduce"}, {"run"}, {"sim"},           {"timing-probe"},
      {"model", "compare"}, {"model", "appendix-f"}, {"model", "limit"}, {"model", "sweep"}};
  for (const auto& c : commands) {
    std::vector<std::string> bad = c;
    bad.push_back("--no-such-option");
    Ran r = sds920(d, bad);
    EXPECT_EQ(r.status, 1) << c[0] << " " << c.back() << ": " << r.err;
    // CLI11's message: the first thing wrong (the option, or an argument it lacks).
    EXPECT_NE(r.err.find("Run with --help for more information."), std::string::npos) << c.back() << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.back() << ": " << r.out;
    std::vector<std::string> help = c;
    help.push_back("--help");
    Ran h = sds920(d, help);
    EXPECT_EQ(h.status, 0) << c.back() << ": " << h.err;
    EXPECT_NE(h.out.find("Usage"), std::string::npos) << c.back() << ": " << h.out;
  }
  Ran option = sds920(d, {"go", "x.f", "--no-such-option"});  // CLI11: 109 (extras)
  EXPECT_EQ(option.status, 1) << option.err;
  EXPECT_NE(option.err.find("--no-such-option"), std::string::npos) << option.err;
  Ran none = sds920(d, {});  // a subcommand is required (CLI11: 106)
  EXPECT_EQ(none.status, 1) << none.err;
  EXPECT_NE(none.err.find("subcommand"), std::string::npos) << none.err;
  Ran unknown = sds920(d, {"no-such-command"});  // CLI11: 109 (extras)
  EXPECT_EQ(unknown.status, 1) << unknown.err;
  Ran bad_value = sds920(d, {"go", "x.f", "--max-seconds", "many"});  // CLI11: 105 (conversion)
  EXPECT_EQ(bad_value.status, 1) << bad_value.err;
  EXPECT_NE(bad_value.err.find("many"), std::string::npos) << bad_value.err;
  Ran missing = sds920(d, {"go", "x.f", "--max-seconds"});  // an option without its argument
  EXPECT_EQ(missing.status, 1) << missing.err;
  Ran version = sds920(d, {"--version"});
  EXPECT_EQ(version.status, 0) << version.err;
}

// ----------------------------------------------------------------- nothing lost

TEST(RunsCli, AFullDiskIsAnErrorNeverSuccess) {
  const fs::path d = dir("full");
  write(d, "hello.f", kHello);
  Ran out = sds920(d, {"go", "hello.f"}, "/dev/full");
  EXPECT_NE(out.status, 0);
  EXPECT_NE(out.err.find("standard output: cannot write"), std::string::npos) << out.err;
  for (const char* opt : {"--printer", "--typewriter", "--map"}) {
    Ran r = sds920(d, {"go", "hello.f", opt, "/dev/full"});
    EXPECT_NE(r.status, 0) << opt;
    EXPECT_NE(r.err.find("/dev/full"), std::string::npos) << opt << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write"), std::string::npos) << opt << ": " << r.err;
  }
}

TEST(RunsCli, ADirectoryOrAnUnwritablePathIsAnError) {
  const fs::path d = dir("directory");
  write(d, "hello.f", kHello);
  fs::create_directories(d / "sub");
  for (const char* opt : {"--printer", "--typewriter", "--map"}) {
    for (const std::string& path : {(d / "sub").string(), (d / "no" / "such" / "x").string()}) {
      Ran r = sds920(d, {"go", "hello.f", opt, path});
      EXPECT_NE(r.status, 0) << opt << ' ' << path;
      EXPECT_NE(r.err.find(path), std::string::npos) << opt << ": " << r.err;
    }
  }
}

// Every output option of every subcommand (asm, link, fortran, model): /dev/full, a
// folder, a path in a folder that does not exist. Each gives a message naming the path
// and a non-zero exit, never a success with a truncated or missing file.
TEST(RunsCli, EveryOutputOptionOfEverySubcommandReportsAnUnwritablePath) {
  const fs::path d = dir("every_output");
  for (const char* s : {"demo.s", "twice.s"}) fs::copy_file(fs::path(SDS_SOURCE_DIR) / "examples" / s, d / s);
  write(d, "hello.f", kHello);
  ASSERT_EQ(sds920(d, {"asm", "demo.s", "-o", "demo.rel"}).status, 0);
  ASSERT_EQ(sds920(d, {"asm", "twice.s", "-o", "twice.rel"}).status, 0);
  fs::create_directories(d / "sub");
  const std::vector<std::vector<std::string>> commands = {
      {"asm", "demo.s", "-o", "@"},
      {"asm", "demo.s", "-o", "x.rel", "--listing", "@"},
      {"asm", "demo.s", "-o", "x.rel", "--deck", "@"},
      {"link", "demo.rel", "twice.rel", "-o", "@"},
      {"link", "demo.rel", "twice.rel", "-o", "x.img", "--map", "@"},
      {"link", "demo.rel", "twice.rel", "-o", "x.img", "--tape", "@"},
      {"link", "demo.rel", "twice.rel", "-o", "x.img", "--deck", "@"},
      {"fortran", "hello.f", "-o", "@"},
      {"fortran", "hello.f", "-o", "x.s", "--listing", "@"},
      {"fortran", "hello.f", "-o", "x.s", "--deck", "@"},
      {"model", "odp", "--cycles", "2", "--csv", "@"},
      {"model", "idp", "--csv", "@"},
      {"model", "compare", "--cycles", "2", "--csv", "@"},
      {"model", "limit", "--csv", "@"},
      {"model", "sweep", "--param", "F1=60:70:2", "--csv", "@"},
  };
  for (const auto& c : commands) {
    for (const std::string& path : {std::string("/dev/full"), (d / "sub").string(), (d / "no" / "such" / "x").string()}) {
      std::vector<std::string> args = c;
      std::string shown;
      for (std::string& a : args) {
        if (a == "@") a = path;
        shown += a + " ";
      }
      Ran r = sds920(d, args);
      EXPECT_NE(r.status, 0) << shown;
      EXPECT_NE(r.err.find(path + ": cannot write"), std::string::npos) << shown << ": " << r.err;
    }
  }
  // Standard output is an output too.
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"disasm", "demo.rel"}, {"link", "demo.rel", "twice.rel", "-o", "y.img", "--map", "-"},
           {"model", "odp", "--cycles", "2"}, {"asm", "demo.s", "-o", "y.rel", "--listing", "/dev/stdout"}}) {
    Ran r = sds920(d, args, "/dev/full");
    EXPECT_NE(r.status, 0) << args[0];
    EXPECT_NE(r.err.find("cannot write (No space left on device)"), std::string::npos) << args[0] << ": " << r.err;
  }
  // The figures' and the reproduction's folders.
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"figures", "--only", "E7", "--out", "/dev/full"}, {"reproduce", "idp", "--out", "/dev/full"}}) {
    Ran r = sds920(d, args);
    EXPECT_EQ(r.status, 1) << args[0];
    EXPECT_NE(r.err.find("/dev/full: cannot make the folder"), std::string::npos) << args[0] << ": " << r.err;
  }
}

// SIGTERM while `go` prints: the printer file ends with a whole line, the lines are the
// program's in order, and the status says the signal.
TEST(RunsCli, SigtermDuringGoLeavesCompleteFiles) {
  const fs::path d = dir("sigterm_go");
  write(d, "many.f", "      DO 1 I = 1, 30000\n      PRINT 10, I\n   10 FORMAT(6H LINE I6)\n    1 CONTINUE\n"
                     "      STOP\n      END\n");
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(d.c_str()) != 0) _exit(126);
    const int fn = open("/dev/null", O_RDWR);
    dup2(fn, 0), dup2(fn, 1), dup2(fn, 2);
    execl(kSds920.c_str(), kSds920.c_str(), "go", "many.f", "--printer", "p.txt", nullptr);
    _exit(127);
  }
  std::error_code ec;
  auto size = [&] {
    const auto n = fs::file_size(d / "p.txt", ec);
    return ec ? 0 : n;
  };
  for (int i = 0; i < 60000 && size() < 20000; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const std::string part = slurp(d / "p.txt");
  ASSERT_GT(part.size(), 0u);
  // A line is printed whole when its print operation ends and its line feed comes with
  // the next spacing command (LinePrinter::disconnect), so the stop may fall between the
  // two: the last line may lack its '\n', but never its characters.
  std::istringstream in(part);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find("LINE");
    if (at == std::string::npos) continue;
    ++n;
    EXPECT_EQ(line.size() - at, 4u + 1u + 6u) << "the printer file stops mid-line: " << line;  // LINE, blank, I6
    EXPECT_EQ(std::stoi(line.substr(at + 4)), n) << line;
  }
  EXPECT_GT(n, 100);
  EXPECT_LT(n, 30000);
}

// SIGTERM during `reproduce odp`: every file it writes is there and complete up to the
// stop: the map, the typewriter's paper up to its last character, timing.json and
// comparison.csv for the cycles done, and both pictures as whole PNG files.
TEST(RunsCli, SigtermDuringReproduceOdpWritesEveryFile) {
  const fs::path d = dir("sigterm_reproduce");
  Ran r = sds920(d, {"reproduce", "odp", "--cycles", "100000", "--out", "out", "--quiet"}, "",
                 "[reproduce] cycle 3:", SIGTERM);
  EXPECT_EQ(r.status, 128 + SIGTERM) << r.err;
  EXPECT_NE(r.err.find("stopped by SIGTERM"), std::string::npos) << r.err;
  const fs::path o = d / "out";
  const std::string map = slurp(o / "map.txt");
  EXPECT_NE(map.find("$$$$$$$$\t03216"), std::string::npos) << map;  // the main program, named as the original loader does
  const std::string paper = slurp(o / "typewriter.txt");
  EXPECT_GE(count(paper, "RPM"), 3) << paper;
  const std::string json = slurp(o / "timing.json");
  ASSERT_FALSE(json.empty());
  EXPECT_EQ(json.substr(json.size() - 2), "}\n");
  const auto cycles_at = json.find("\"engine_cycles\": ");
  ASSERT_NE(cycles_at, std::string::npos) << json;
  const int cycles = std::stoi(json.substr(cycles_at + 17));
  EXPECT_GE(cycles, 3);
  const std::string csv = slurp(o / "comparison.csv");
  EXPECT_EQ(count(csv, "\n"), cycles + 1) << csv;
  for (const char* png : {"plotter.png", "oscilloscope.png"}) {
    const std::string p = slurp(o / png);
    ASSERT_GT(p.size(), 12u) << png;
    EXPECT_EQ(p.substr(1, 3), "PNG") << png;
    EXPECT_EQ(p.substr(p.size() - 8, 4), "IEND") << png << ": not a whole PNG";
  }
}

}  // namespace
