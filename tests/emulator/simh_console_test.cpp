// The console against SIMH 3.8-1: the same console input (script, keys on standard
// input, do files) runs through /usr/bin/sds and through `sds920 sim`, and what both
// print must be the same, line for line, after two normalisations:
//  - SIMH's banner ("SDS 940 simulator V3.8-1") is dropped;
//  - an error is compared by its message: SIMH prints "FILE> COMMAND" and the message
//    on standard output, ours "FILE:LINE: MESSAGE[ (detail)]: COMMAND" on standard error;
//    both become "ERROR MESSAGE".
// Files a case names (the console log) are compared the same way. Every difference that
// remains between the two consoles is listed in docs/CONSOLE.md; the cases below stay
// clear of them, and KnownDifferences pins the ones the documentation describes.
#include <gtest/gtest.h>

#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
constexpr const char* kSimh = "/usr/bin/sds";
const std::string kOurs = std::string(SDS_BINARY_DIR) + "/app/sds920";

struct Case {
  std::string name;
  std::string script;
  std::string keys;                                        // standard input: the 920's keyboard
  std::vector<std::pair<std::string, std::string>> files;  // written beside the script
  std::vector<std::string> compare;                        // files both must write alike
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run(const std::string& command) {
  std::string out;
  FILE* f = popen(command.c_str(), "r");
  if (!f) return out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
  pclose(f);
  return out;
}

bool simh_message(const std::string& l) {
  static const char* kMessages[] = {"Unknown command", "Invalid argument", "Too few arguments", "Too many arguments",
                                    "Address space exceeded", "Non-existent device", "Non-existent parameter",
                                    "File open error", "Command not allowed", "Nested DO command limit exceeded"};
  for (const char* m : kMessages)
    if (l == m) return true;
  return false;
}

std::string normalise(std::string text, bool simh) {
  const std::string banner = "\nSDS 940 simulator V3.8-1\n";
  if (auto p = text.find(banner); simh && p != std::string::npos) text.erase(p, banner.size());
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  static const std::regex ours(R"(^[^ :]+:[0-9]+: ([^:(]*?)( \(.*\))?: .*$)");
  static const std::regex echo(R"(^[^ ]+> .*$)");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    std::smatch m;
    if (simh) {
      // "FILE> COMMAND" then the message; with do -v the command was echoed as "do> ".
      if (std::regex_match(l, echo) && l.rfind("do> ", 0) != 0 && i + 1 < lines.size() && simh_message(lines[i + 1])) continue;
      if (simh_message(l)) {
        out += "ERROR " + l + "\n";
        continue;
      }
    } else if (std::regex_match(l, m, ours)) {
      out += "ERROR " + m[1].str() + "\n";
      continue;
    }
    out += l + "\n";
  }
  return out;
}

// Runs the case in DIR/simh and DIR/ours; returns {simh, ours} outputs, normalised.
std::pair<std::string, std::string> run_both(const Case& c) {
  const fs::path dir = fs::path(testing::TempDir()) / "simh_console" / c.name;
  std::pair<std::string, std::string> r;
  for (const bool simh : {true, false}) {
    const fs::path d = dir / (simh ? "simh" : "ours");
    fs::remove_all(d);
    fs::create_directories(d);
    std::ofstream(d / "case.sim") << c.script << (c.script.ends_with("exit\n") ? "" : "exit\n");
    std::ofstream(d / "keys", std::ios::binary) << c.keys;
    for (const auto& [name, text] : c.files) std::ofstream(d / name) << text;
    const std::string cmd = "cd '" + d.string() + "' && " + (simh ? std::string(kSimh) : kOurs + " sim") +
                            " case.sim < keys 2>&1";
    (simh ? r.first : r.second) = normalise(run(cmd), simh);
  }
  return r;
}

class SimhConsole : public ::testing::TestWithParam<Case> {};

TEST_P(SimhConsole, PrintsWhatSimhPrints) {
  if (!fs::exists(kSimh)) GTEST_SKIP() << kSimh << " not installed (Debian package simh)";
  ASSERT_TRUE(fs::exists(kOurs)) << kOurs;
  const Case& c = GetParam();
  auto [simh, ours] = run_both(c);
  EXPECT_GT(simh.size(), 10u);
  EXPECT_EQ(ours, simh) << c.name;
  const fs::path dir = fs::path(testing::TempDir()) / "simh_console" / c.name;
  for (const std::string& f : c.compare) {
    ASSERT_TRUE(fs::exists(dir / "simh" / f)) << f;
    EXPECT_EQ(normalise(slurp(dir / "ours" / f), false), normalise(slurp(dir / "simh" / f), true)) << c.name << ": " << f;
  }
}

const Case kCases[] = {
    {"examine_deposit",
     "set cpu 16k\nd 100 LDA 200\nd 101 12345670\nd 102 HLT\nex 100/2\nex 100:101\nex 100-102\nex 100,102\n"
     "ex -m 100\nex -m 102\nex -c 101\nex -h 101\nex -o 101\nex -d 101\nex -d -h 101\nex -q 101\nex -a 101\n"
     "d 103 301\nd 104 12\nd 105 41\nex -a 103-105\nd a 12\nex -d a\nex -h a\nex -o a\nex -m a\nex -c a\nex -h p\n"
     "ex a,b\nex a-x\nex a-b,100\ne 200:201\ndep -h 106 ff\ndep -d 107 100\ndep -a 110 A\ndep 111 'B\n"
     "dep -c 112 ABCD\ndep -c 113 AB\ndep -c 114 a b\ndep 115 \"CD\nex 106-115\ndep 116-120 7\ndep 121/2 5\n"
     "ex 116-123\ndep -d a 16777215\nex a\nex -d a\nex bpt1\nd bpt2 1\nex bpt1-bpt4\nex ov\nd ov 1\nex -d ov\n"
     "d p 100\nex p\nd -m 124 LDA* 200,2\nex -m 124\nex -c 0-1\nd 125 77777777\nex -c 125\nex -h 125\nex -d 125\n"
     "d -c 126 ?!A\nex 126\nex -c 126\n",
     "", {}, {}},
    {"examine_deposit_errors",
     "set cpu 16k\nex\nd\nd 100\nd 100 1 2\nd 100 99\nd zz 1\nd -d a 16777216\nd -h b 1000000\nd -a a B\n"
     "d 113 -1\nex 200-100\nex 100/0\nex 100/\nex /3\nex 100:\nex 40000\nex 37776-40001\nd 40000 1\nd -c 116 ?\n"
     "ex pc\nex 100;ex 101\nd 103 FOO 1\nfoo\nset\nset cpu\nset cpu 32q\nshow\nshow foo\nset foo 1\n",
     "", {}, {}},
    {"breakpoints",
     "d 100 MIN 300\nd 101 MIN 300\nd 102 MIN 300\nd 103 BRU 100\nbr 101[3]\nshow break\ngo 100\nex 300\n"
     "show break\nc\nex 300\ngo\nex 300\ngo 101\nex 300\nbr 100;ex 300;ex p\nshow break\ngo 102\nstep\nstep\n"
     "go 100\nnobr 101\nbr 101[2];ex a\nshow break\nc\nc\nnobr 100-101\nbr 100-102[2]\nshow break\nnobr 100/3\n"
     "br 100/2[4]\nsh br\nnobr 100:101\nbr -e 102\nsh br\nbr 102[x]\nbr zz\nnobr 500\nbr 102,103;ex a\nsh br\n"
     "br 104 105\nsh br 104\nsh br 100-103\nsh br 500\nbr -r 300\nnobr all\nsh br\n",
     "", {}, {}},
    {"breakpoint_at_p",
     "d 100 MIN 300\nd 101 MIN 300\nd 102 MIN 300\nd 103 BRU 100\nbr 101\ngo 100\nex 300\nd p 101\ngo\nex 300\n"
     "d p 101\nc\nex 300\nstep\nex 300\nnobr\nsh br\nbr\nsh br\nd 110 BRU 110\nbr 110\ngo 110\nstep\nstep 3\n"
     "d 111 MIN 300\nbr 111;2\ngo 111\nsh br\n",
     "", {}, {}},
    {"run_step_go",
     "set cpu 16k\nd 100 LDA 200\nd 101 ADD 201\nd 102 STA 200\nd 103 BRX 100\nd 104 HLT\nd 201 1\nd x 77777770\n"
     "go 100\nshow time\nex 200\nstep 3\nshow time\nex p\nd 105 HLT\nd 106 BRU 105\ngo 106\nc 1\ns\nshow time\n"
     "go 1 2\ngo 99999\nstep 0\nstep x\nstep 1 2\n",
     "", {}, {}},
    {"do_files",
     "do sub.do 100 77\ndo sub.do 100,101 5 x y\nex 100-101\ndo nonexist.do\ndo -v sub.do 102 3\ndo deep.do\n"
     "echo    two   spaces\necho\n",
     "",
     {{"sub.do", "echo in sub %1 %2 [%0] %3\nd %1 %2\nex %1\nfoo\nex 100\n"}, {"deep.do", "do deep.do\n"}},
     {}},
    {"console_log",
     "set console log=one.log\nd 100 5\nex 100\nfoo\nset console nolog\nex 100\nset console log=one.log\nex 101\n"
     "set console log=two.log\nex 102\nset console nolog\nset console nolog\nset console log\n",
     "", {}, {"one.log", "two.log"}},
    {"save_restore",
     "d 100 5\nd a 1234\nd x 77\nsave st.sav\nd 100 7\nd a 0\nd x 0\nrestore st.sav\nex 100\nex a\nex x\n", "", {}, {}},
    {"shell_escape", "! echo hello from the shell\nex 0\n", "", {}, {}},
    {"keyboard_on_standard_input",
     "d 100 EOM 2001\nd 101 WIM 300\nd 102 WIM 301\nd 103 WIM 302\nd 104 WIM 303\nd 105 HLT\ngo 100\nex 300-303\n",
     "AB1\r", {}, {}},
};

INSTANTIATE_TEST_SUITE_P(Cases, SimhConsole, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return info.param.name; });

// The differences docs/CONSOLE.md describes, so that the list stays true.
TEST(SimhConsole, KnownDifferences) {
  if (!fs::exists(kSimh)) GTEST_SKIP() << kSimh << " not installed (Debian package simh)";
  auto [simh, ours] = run_both({"known_differences",
                                "d 100 12345670\nex -m 100\nd 101 60606060\nex -c 101\nex 100 101\nreset\nex p\n"
                                "br 40000\nd 102 7\nd -c 102 &\nex 102\n",
                                "", {}, {}});
  // POPs: SIMH 3.8-1 spells the indirect bit into the address, we as POP*.
  EXPECT_NE(simh.find("100:\tPOP 23,45670"), std::string::npos) << simh;
  EXPECT_NE(ours.find("100:\tPOP* 23,5670"), std::string::npos) << ours;
  // Code 060 is '_' in SIMH 3.8-1 (its bug), the blank for us.
  EXPECT_NE(simh.find("101:\t____"), std::string::npos) << simh;
  EXPECT_NE(ours.find("101:\t    "), std::string::npos) << ours;
  // `ex A B`: SIMH examines the first list only, we every word.
  EXPECT_EQ(simh.find("101:\t60606060"), std::string::npos) << simh;
  EXPECT_NE(ours.find("101:\t60606060"), std::string::npos) << ours;
  // Breakpoints beyond the 920's 14-bit address: SIMH takes them, we refuse them.
  EXPECT_EQ(simh.find("ERROR Address space exceeded"), std::string::npos) << simh;
  EXPECT_NE(ours.find("ERROR Address space exceeded"), std::string::npos) << ours;
  // A character with no 920 code: SIMH deposits code 0, we refuse it.
  EXPECT_NE(simh.find("102:\t00000000"), std::string::npos) << simh;
  EXPECT_NE(ours.find("102:\t00000007"), std::string::npos) << ours;
  EXPECT_NE(ours.find("ERROR Invalid argument"), std::string::npos) << ours;
}

// A console on a terminal (a pseudo-terminal): each step writes its keys, then reads
// what comes for `ms` milliseconds. Returns everything the console printed.
std::string on_terminal(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, int>>& steps) {
  int fd = -1;
  const pid_t pid = forkpty(&fd, nullptr, nullptr, nullptr);
  if (pid < 0) return "forkpty failed";
  if (pid == 0) {
    std::vector<char*> a;
    for (const std::string& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  std::string out;
  auto read_for = [&](int ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 20) <= 0) continue;
      char buf[4096];
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n <= 0) return;
      out.append(buf, static_cast<std::size_t>(n));
    }
  };
  read_for(500);
  for (const auto& [keys, ms] : steps) {
    if (write(fd, keys.data(), keys.size()) != static_cast<ssize_t>(keys.size())) break;
    read_for(ms);
  }
  read_for(300);
  close(fd);
  int status = 0;
  waitpid(pid, &status, 0);
  return out;
}

// ^E stops a running program, as SIMH's stop key; the console then takes commands.
TEST(SimhConsole, StopKeyStopsTheRunningMachine) {
  if (!fs::exists(kSimh)) GTEST_SKIP() << kSimh << " not installed (Debian package simh)";
  const std::vector<std::pair<std::string, int>> steps = {
      {"d 100 BRU 100\r", 300}, {"go 100\r", 800}, {"\005", 500}, {"ex p\r", 300}, {"exit\r", 300}};
  const std::string simh = on_terminal({kSimh}, steps);
  const std::string ours = on_terminal({kOurs, "sim"}, steps);
  for (const std::string& o : {simh, ours}) {
    EXPECT_NE(o.find("\r\nSimulation stopped, P: 00100 (BRU 100)\r\nsim> ex p\r\nP:\t00100\r\n"), std::string::npos) << o;
    EXPECT_NE(o.find("Goodbye"), std::string::npos) << o;
  }
}

// Keys typed while the machine runs go to the 920's keyboard: the program reads them.
TEST(SimhConsole, KeysTypedWhileRunningGoToTheProgram) {
  if (!fs::exists(kSimh)) GTEST_SKIP() << kSimh << " not installed (Debian package simh)";
  const std::vector<std::pair<std::string, int>> steps = {
      {"d 100 EOM 2001\rd 101 WIM 300\rd 102 WIM 301\rd 103 HLT\r", 300}, {"go 100\r", 500},
      {"K", 300}, {"7", 500}, {"ex 300-301\r", 300}, {"exit\r", 300}};
  const std::string simh = on_terminal({kSimh}, steps);
  const std::string ours = on_terminal({kOurs, "sim"}, steps);
  for (const std::string& o : {simh, ours}) {
    EXPECT_NE(o.find("HALT instruction, P: 00104"), std::string::npos) << o;
    EXPECT_NE(o.find("300:\t00000042\r\n301:\t00000007\r\n"), std::string::npos) << o;
  }
}

}  // namespace
