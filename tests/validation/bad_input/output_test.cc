// Results are never lost and output errors are never silent (bad_input/README.md): SIGINT,
// SIGTERM and SIGHUP stop `simulate` through the simulator's cancel path with the rows so far
// written and exit status 128 + signal; a closed stderr pipe does not kill the run; an output
// that cannot be created is an error before the run; a full device (/dev/full) is an error for
// every command that writes, never a replaced device or a silent success; bad option values of
// the linear commands are errors naming the option.
// The real flexdyn-cli runs as a child process; every wait is bounded (no hang of ctest).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/results_csv.h"
#include "test_paths.h"

namespace flexdyn {
namespace {

namespace fs = std::filesystem;

constexpr int kWallLimitSeconds = 60;

bool IsCharDevice(const char* path) {
  struct stat s {};
  return ::stat(path, &s) == 0 && S_ISCHR(s.st_mode);
}

// `.part` files in the directory of `path` whose name starts with path's file name.
int NumPartFilesOf(const std::string& path) {
  const fs::path p(path);
  int n = 0;
  for (const auto& entry : fs::directory_iterator(p.parent_path())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(p.filename().string(), 0) == 0 && entry.path().extension() == ".part") ++n;
  }
  return n;
}

struct CliRun {
  int status = -1;  // exit status; 124: killed by the timeout
  std::string output;
};

// flexdyn-cli <args> under `timeout`, stderr (and stdout unless `stdout_to` is given) captured.
CliRun RunCli(const std::string& args, const std::string& stdout_to = "") {
  CliRun run;
  std::string command = "timeout -k 5 " + std::to_string(kWallLimitSeconds) + " " +
                        test::CliPath() + " " + args + " 2>&1";
  if (!stdout_to.empty()) command += " >" + stdout_to;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// A child flexdyn-cli with its stderr on a pipe.
class Child {
 public:
  // `close_stderr_now`: the read end is closed at once (a reader that went away).
  Child(const std::vector<std::string>& args, bool close_stderr_now = false) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(fds[0]);
      ::dup2(fds[1], STDERR_FILENO);
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[1]);
      std::vector<char*> argv;
      std::string cli = test::CliPath();
      argv.push_back(cli.data());
      std::vector<std::string> copy = args;
      for (std::string& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(cli.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    if (close_stderr_now) {
      ::close(fds[0]);
    } else {
      read_fd_ = fds[0];
    }
  }
  ~Child() {
    if (read_fd_ >= 0) ::close(read_fd_);
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  const std::string& output() const { return output_; }

  // Reads stderr until it holds `text` (true) or the time is up / the pipe ends (false).
  bool WaitFor(const std::string& text, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (output_.find(text) == std::string::npos) {
      const int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                            end - std::chrono::steady_clock::now())
                                            .count());
      if (left <= 0 || !ReadSome(left)) return false;
    }
    return true;
  }

  // Reads the rest of stderr and waits (bounded) for the exit; the raw wait status, or -1.
  int Wait(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        reaped_ = true;
        while (read_fd_ >= 0 && ReadSome(100)) {
        }
        return status;
      }
      if (std::chrono::steady_clock::now() > end) return -1;
      if (read_fd_ < 0 || !ReadSome(50)) ::usleep(20000);
    }
  }

 private:
  bool ReadSome(int timeout_ms) {
    if (read_fd_ < 0) return false;
    pollfd p{read_fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    char buffer[4096];
    const ssize_t n = ::read(read_fd_, buffer, sizeof(buffer));
    if (n <= 0) {
      ::close(read_fd_);
      read_fd_ = -1;
      return false;
    }
    output_.append(buffer, static_cast<size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int read_fd_ = -1;
  bool reaped_ = false;
  std::string output_;
};

// ---------------------------------------------------------------------------------------------
// Signals

struct SignalCase {
  int signal_number;
  const char* name;
  int exit_status;
};

class SimulateSignalTest : public ::testing::TestWithParam<SignalCase> {};

// hub_appendage (2.8 s for its 200 s) run to 20 000 s: minutes, so the signal always comes
// mid-run. The signal is sent once the first progress line is out (the run is integrating).
TEST_P(SimulateSignalTest, StopsTheRunWritesTheRowsSoFarAndExitsWith128PlusSignal) {
  const SignalCase c = GetParam();
  const std::string csv = test::ScratchPath(std::string("bad_input_signal_") + c.name + ".csv");
  fs::remove(csv);
  Child child({"simulate", test::SourcePath("samples/hub_appendage.yaml"), "--t-end", "20000",
               "--out", csv});
  ASSERT_TRUE(child.started());
  ASSERT_TRUE(child.WaitFor("simulate: t = ", kWallLimitSeconds)) << child.output();
  EXPECT_EQ(NumPartFilesOf(csv), 1) << "the output is created before the run";
  EXPECT_FALSE(fs::exists(csv));
  ASSERT_EQ(::kill(child.pid(), c.signal_number), 0);
  const int status = child.Wait(kWallLimitSeconds);
  ASSERT_NE(status, -1) << "no exit after " << c.name << "\n" << child.output();
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping\n" << child.output();
  EXPECT_EQ(WEXITSTATUS(status), c.exit_status) << child.output();
  EXPECT_NE(child.output().find(std::string("flexdyn-cli: stopped by ") + c.name + " at t = "),
            std::string::npos)
      << child.output();
  EXPECT_NE(child.output().find("kept in " + csv), std::string::npos) << child.output();
  // The rows so far: at least the first output (it preceded the progress line), on the 0.1 s
  // grid, finite, ending well before t_end; no .part left.
  Diagnostics diags;
  const std::optional<io::ResultsTable> table = io::ReadResultsCsv(csv, &diags);
  ASSERT_TRUE(table.has_value()) << diags.FormatAll() << child.output();
  ASSERT_GE(table->num_rows(), 2) << child.output();
  const std::vector<double>& t = table->column("t");
  for (int i = 0; i < table->num_rows(); ++i)
    EXPECT_NEAR(t[static_cast<size_t>(i)], 0.1 * i, 1e-9) << "row " << i;
  EXPECT_LT(t.back(), 20000.0);
  for (int j = 0; j < table->num_columns(); ++j)
    EXPECT_TRUE(std::isfinite(table->column(j).back())) << table->names()[static_cast<size_t>(j)];
  EXPECT_NE(child.output().find("simulate: " + std::to_string(table->num_rows()) +
                                " rows written to " + csv),
            std::string::npos)
      << child.output();
  EXPECT_EQ(NumPartFilesOf(csv), 0);
}

INSTANTIATE_TEST_SUITE_P(Signals, SimulateSignalTest,
                         ::testing::Values(SignalCase{SIGINT, "SIGINT", 130},
                                           SignalCase{SIGTERM, "SIGTERM", 143},
                                           SignalCase{SIGHUP, "SIGHUP", 129}),
                         [](const ::testing::TestParamInfo<SignalCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(SimulateOutputTest, ClosedStderrPipeDoesNotKillTheRun) {
  // Progress lines go to a pipe nobody reads any more: SIGPIPE is ignored, the writes fail, the
  // run goes on and the CSV is complete (three_axis_slew: 400 s at 0.5 s = 801 rows).
  const std::string csv = test::ScratchPath("bad_input_closed_pipe.csv");
  fs::remove(csv);
  Child child({"simulate", test::SourcePath("samples/three_axis_slew.yaml"), "--out", csv},
              /*close_stderr_now=*/true);
  ASSERT_TRUE(child.started());
  const int status = child.Wait(kWallLimitSeconds);
  ASSERT_NE(status, -1);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  Diagnostics diags;
  const std::optional<io::ResultsTable> table = io::ReadResultsCsv(csv, &diags);
  ASSERT_TRUE(table.has_value()) << diags.FormatAll();
  EXPECT_EQ(table->num_rows(), 801);
}

// ---------------------------------------------------------------------------------------------
// Output files

TEST(SimulateOutputTest, UncreatableOutputIsAnErrorBeforeTheRun) {
  const std::string plain = test::ScratchPath("bad_input_plain_file");
  std::ofstream(plain) << "x";
  const std::string out = plain + "/results.csv";  // under a regular file
  const CliRun run =
      RunCli("simulate '" + test::SourcePath("samples/three_axis_slew.yaml") + "' --out '" + out + "'");
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("flexdyn-cli: error: cannot write '" + out + "'"), std::string::npos)
      << run.output;
  // Before the run: no progress, no rows.
  EXPECT_EQ(run.output.find("simulate: t = "), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("rows written"), std::string::npos) << run.output;
}

TEST(SimulateOutputTest, FullDeviceIsAnErrorAndIsNotReplaced) {
  if (!IsCharDevice("/dev/full")) GTEST_SKIP() << "/dev/full is missing";
  const CliRun run = RunCli("simulate '" + test::SourcePath("samples/rigid_tumbler.yaml") +
                            "' --t-end 1 --out /dev/full");
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("flexdyn-cli: error: cannot write '/dev/full': No space left on device"),
            std::string::npos)
      << run.output;
  EXPECT_TRUE(IsCharDevice("/dev/full"));
}

TEST(SimulateOutputTest, NullDeviceIsWrittenInPlace) {
  if (!IsCharDevice("/dev/null")) GTEST_SKIP() << "/dev/null is missing";
  const CliRun run = RunCli("simulate '" + test::SourcePath("samples/rigid_tumbler.yaml") +
                            "' --t-end 1 --out /dev/null");
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("rows written to /dev/null"), std::string::npos) << run.output;
  EXPECT_TRUE(IsCharDevice("/dev/null"));
}

TEST(SimulateOutputTest, FailedRunKeepsAnOlderResultsFileUntilTheNewOneIsComplete) {
  // The output replaces an existing file only once it is complete: a run refused for its values
  // leaves the old file as it was.
  const std::string csv = test::ScratchPath("bad_input_keep_old.csv");
  std::ofstream(csv) << "old\n";
  const CliRun run = RunCli("simulate '" + test::SourcePath("samples/rigid_tumbler.yaml") +
                            "' --rtol 2 --out '" + csv + "'");
  EXPECT_EQ(run.status, 2) << run.output;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "old");
  EXPECT_EQ(NumPartFilesOf(csv), 0);
}

// Every linear command that writes: --out /dev/full and stdout on /dev/full exit non-zero with
// a message; so do eig's and rlocus's extra files and linearize's MAT-file (through a link to
// /dev/full, so the .mat branch is taken).
TEST(LinearOutputTest, FullDeviceIsAnErrorForEveryWritingCommand) {
  if (!IsCharDevice("/dev/full")) GTEST_SKIP() << "/dev/full is missing";
  const std::string model = "'" + test::SourcePath("samples/pendulum_chain.yaml") + "' --equilibrium";
  const std::string channel = " --input force.hinge.h1.theta3 --output sensor.tip.pos_y";
  const std::string link = test::ScratchPath("bad_input_full.mat");
  fs::remove(link);
  fs::create_symlink("/dev/full", link);
  struct Case {
    std::string args;
    std::string stdout_to;  // "" : stdout captured
    std::string message;
  };
  const std::vector<Case> cases = {
      {"eig " + model + " --out /dev/full", "", "cannot write '/dev/full': No space left"},
      {"eig " + model, "/dev/full", "cannot write to standard output"},
      {"tf " + model + channel + " --out /dev/full", "", "cannot write '/dev/full'"},
      {"tf " + model + channel, "/dev/full", "cannot write to standard output"},
      {"freqresp " + model + channel + " --out /dev/full", "", "cannot write '/dev/full'"},
      {"freqresp " + model + channel, "/dev/full", "cannot write to standard output"},
      {"linearize " + model + " --out /dev/full", "", "cannot write '/dev/full'"},
      {"linearize " + model, "/dev/full", "cannot write to standard output"},
      {"linearize " + model + " --out '" + link + "'", "", "No space left on device"},
      {"eig " + model + " --vectors /dev/full --out /dev/null", "", "cannot write '/dev/full'"},
      {"rlocus " + model + channel + " --info /dev/full --out /dev/null", "",
       "cannot write '/dev/full'"},
      {"validate '" + test::SourcePath("samples/pendulum_chain.yaml") + "'", "/dev/full",
       "cannot write to standard output"},
  };
  for (const Case& c : cases) {
    const CliRun run = RunCli(c.args, c.stdout_to);
    EXPECT_EQ(run.status, 1) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.args << "\n" << run.output;
  }
  EXPECT_TRUE(IsCharDevice("/dev/full"));
  EXPECT_TRUE(fs::is_symlink(link));
}

TEST(LinearOutputTest, OutFileIsWrittenAtomically) {
  // The same commands into a regular file: complete, no .part left.
  const std::string out = test::ScratchPath("bad_input_eig.csv");
  std::ofstream(out) << "old\n";
  const CliRun run = RunCli("eig '" + test::SourcePath("samples/pendulum_chain.yaml") +
                            "' --equilibrium --out '" + out + "'");
  EXPECT_EQ(run.status, 0) << run.output;
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("re,im,wn_rad_s,freq_Hz,zeta", 0), 0u) << header;
  EXPECT_EQ(NumPartFilesOf(out), 0);
}

TEST(MakeBeamOutputTest, FullDeviceBehindASideFileIsAnError) {
  // make-beam writes fixed names into --out-dir: mass.txt there is a link to /dev/full.
  if (!IsCharDevice("/dev/full")) GTEST_SKIP() << "/dev/full is missing";
  const fs::path dir = test::ScratchPath("bad_input_make_beam");
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir / "mass.txt");
  const std::string args = "make-beam --length 2 --mass-per-length 1 --EA 4e7 --EI-y 16 --EI-z 16"
                           " --GJ 10 --elements 4 --modes 2 --out-dir '" + dir.string() + "'";
  const CliRun run = RunCli(args);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("make-beam: error: cannot write '" + (dir / "mass.txt").string() +
                            "': No space left on device"),
            std::string::npos)
      << run.output;
  EXPECT_TRUE(fs::is_symlink(dir / "mass.txt"));
  EXPECT_TRUE(IsCharDevice("/dev/full"));
  // Without the link: every file written, no .part left.
  fs::remove(dir / "mass.txt");
  const CliRun ok = RunCli(args);
  EXPECT_EQ(ok.status, 0) << ok.output;
  for (const char* name : {"nodes.txt", "mass.txt", "modes.txt", "stiffness.txt", "frequencies.txt",
                           "elements.txt"})
    EXPECT_TRUE(fs::is_regular_file(dir / name)) << name;
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();
}

// ---------------------------------------------------------------------------------------------
// Option values of the linear commands: read and checked like the model file's values

TEST(LinearOptionTest, BadValuesAreErrorsNamingTheOption) {
  const std::string model = "'" + test::SourcePath("samples/pendulum_chain.yaml") + "' --equilibrium";
  const std::string channel = " --input force.hinge.h1.theta3 --output sensor.tip.pos_y";
  struct Case {
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"lsim " + model + " --amplitude inf", "--amplitude: 'inf' is not a finite number"},
      {"lsim " + model + " --amplitude nan", "--amplitude: 'nan' is not a finite number"},
      {"lsim " + model + " --input-signal sine --frequency nan",
       "--frequency: 'nan' is not a finite number"},
      {"lsim " + model + " --frequency '2 kg'", "--frequency: unit 'kg' is mass"},
      {"lsim " + model + " --t-final 1e20",
       "--dt 0.01 s is below the time resolution at --t-final = 1e+20 s"},
      {"lsim " + model + " --t-final -5", "--t-final: the value must be positive, got -5 s"},
      {"lsim " + model + " --t-final inf", "--t-final: 'inf' is not a finite number"},
      {"lsim " + model + " --dt 1e-300",
       "--dt 1e-300 s is below the time resolution at --t-final = 10 s"},
      {"lsim " + model + " --dt 0", "--dt: the value must be positive, got 0 s"},
      {"lsim " + model + " --dt 1e-7 --t-final 100", "--dt 1e-07 s gives 1e+09 output rows"},
      {"lsim " + model + " --dt abc", "--dt: 'abc' is not a number"},
      {"rlocus " + model + channel + " --kmax nan", "--kmax: 'nan' is not a finite number"},
      {"rlocus " + model + channel + " --kmax -1", "--kmax: the value must not be negative, got -1"},
      {"rlocus " + model + channel + " --kmax 1e999", "--kmax: '1e999' is not a finite number"},
      {"freqresp " + model + channel + " --wmin inf", "--wmin: 'inf' is not a finite number"},
      {"freqresp " + model + channel + " --wmax -3", "--wmax: the value must not be negative"},
      {"pose '" + test::SourcePath("samples/pendulum_chain.yaml") + "' --at nan",
       "--at: 'nan' is not a finite number"},
  };
  for (const Case& c : cases) {
    const CliRun run = RunCli(c.args);
    EXPECT_EQ(run.status, 2) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(" error: "), std::string::npos) << c.args << "\n" << run.output;
    for (const char* internal : {"stol", "stod", "_M_default_append", "bad_alloc"})
      EXPECT_EQ(run.output.find(internal), std::string::npos) << c.args << "\n" << run.output;
  }
}

TEST(LinearOptionTest, GoodValuesWithUnitsAreAccepted) {
  // --t-final '2 s' --dt '500 ms': rows at 0, 0.5, .. 2 s; the header plus 5 rows.
  const CliRun run = RunCli("lsim '" + test::SourcePath("samples/pendulum_chain.yaml") +
                            "' --equilibrium --input force.hinge.h1.theta3 --t-final '2 s' --dt '500 ms'");
  EXPECT_EQ(run.status, 0) << run.output;
  std::istringstream lines(run.output);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line))
    if (!line.empty() && line[0] != 't' && line.find("warning") == std::string::npos) rows.push_back(line);
  ASSERT_EQ(rows.size(), 5u) << run.output;
  EXPECT_EQ(rows.back().substr(0, 2), "2,") << run.output;
}

}  // namespace
}  // namespace flexdyn
