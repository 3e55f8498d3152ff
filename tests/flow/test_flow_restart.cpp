// Checkpoint and restart of the flow job end to end, through the `carena` executable: a run
// killed by SIGKILL at a random moment and continued with `carena run --resume` reproduces the
// uninterrupted run bit for bit (final fields and force history), with every step exactly once
// in residuals.csv. Cases: tests/flow/cases/restart_cavity.toml (laminar) and
// restart_plate_sst.toml (Menter SST: k and omega with their time levels), each with a checkpoint
// every 5 steps.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/checkpoint_folder.hpp"

namespace carena {
namespace {

namespace fs = std::filesystem;

const std::string kCase = std::string(CARENA_SOURCE_DIR) + "/tests/flow/cases/restart_cavity.toml";
const std::string kTurbulentCase =
    std::string(CARENA_SOURCE_DIR) + "/tests/flow/cases/restart_plate_sst.toml";

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    // quiet: the progress lines of the child are not the test's output
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(CARENA_EXECUTABLE, argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

std::vector<std::string> run_args(const fs::path& out, bool resume,
                                  const std::string& file = kCase) {
  std::vector<std::string> a{CARENA_EXECUTABLE, "run", file, "--output", out.string()};
  a.push_back(resume ? "--resume" : "--overwrite");
  return a;
}

std::vector<long> steps_in(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<long> steps;
  while (std::getline(in, line))
    if (!line.empty()) steps.push_back(std::stol(line.substr(0, line.find(','))));
  return steps;
}

/// A file's whole text.
std::string file_text(const fs::path& f) {
  std::ifstream in(f);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Every array of `want` is in `got`, equal bit for bit.
void expect_same_arrays(const io::Checkpoint& got, const io::Checkpoint& want) {
  for (const auto& [name, array] : want.arrays()) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(got.contains(name));
    if (array.is_real()) {
      EXPECT_EQ(got.reals(name, array.shape), want.reals(name, array.shape));
    } else {
      EXPECT_EQ(got.integers(name, array.shape), want.integers(name, array.shape));
    }
  }
}

/// Runs `file` whole, then three times killed at a random moment after its first checkpoint and
/// resumed; every resumed run must end with the whole run's checkpoint, bit for bit.
void expect_resume_reproduces(const std::string& file, const std::string& tag,
                              const std::vector<std::string>& required = {}) {
  const fs::path root = fs::path(CARENA_BINARY_DIR) / "test-output" / "flow-restart" / tag;
  fs::remove_all(root);
  const fs::path whole = root / "whole", broken = root / "broken";
  ASSERT_EQ(wait_for(spawn(run_args(whole, false, file))), 0);
  const auto reference = io::read_latest_checkpoint(whole / "checkpoints");
  ASSERT_TRUE(reference);
  ASSERT_EQ(reference->step(), 120);
  for (const std::string& name : required) EXPECT_TRUE(reference->contains(name)) << name;

  std::mt19937 rng(20261213);
  int killed_mid_run = 0;
  for (int round = 0; round < 3; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    fs::remove_all(broken);
    const pid_t child = spawn(run_args(broken, false, file));
    // Kill once a checkpoint exists, at a random moment after it (the run takes about 1-3 s).
    const auto start = std::chrono::steady_clock::now();
    while (!fs::exists(broken / "checkpoints" / "latest") &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(
        std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 600)(rng)));
    ::kill(child, SIGKILL);
    const int status = wait_for(child);
    if (WIFSIGNALED(status)) ++killed_mid_run;
    ASSERT_EQ(wait_for(spawn(run_args(broken, true, file))), 0) << "the resumed run failed";
    const auto resumed = io::read_latest_checkpoint(broken / "checkpoints");
    ASSERT_TRUE(resumed);
    EXPECT_EQ(resumed->step(), 120);
    EXPECT_EQ(resumed->time(), reference->time());
    expect_same_arrays(*resumed, *reference);
    // every step once, in order, in the residual history
    const auto steps = steps_in(broken / "residuals.csv");
    ASSERT_EQ(steps.size(), 120u);
    for (std::size_t k = 0; k < steps.size(); ++k) EXPECT_EQ(steps[k], static_cast<long>(k + 1));
    EXPECT_EQ(steps_in(broken / "forces.csv"), steps_in(whole / "forces.csv"));
    if (fs::exists(whole / "bodies.csv")) {  // a body's motion, every row as written
      EXPECT_EQ(file_text(broken / "bodies.csv"), file_text(whole / "bodies.csv"));
    }
  }
  EXPECT_GE(killed_mid_run, 1) << "no kill landed before the run ended: nothing was tested";
}

TEST(FlowRestart, SigkilledRunResumesToTheUninterruptedResultBitForBit) {
  expect_resume_reproduces(kCase, "cavity");
}

TEST(FlowRestart, SigkilledTurbulentRunResumesBitForBit) {
  expect_resume_reproduces(
      kTurbulentCase, "plate_sst",
      {"turbulence/k", "turbulence/k_previous", "turbulence/omega", "turbulence/omega_previous"});
}

TEST(FlowRestart, SigkilledTowedOversetRunResumesBitForBit) {
  // a body grid moving through a resting background: the connectivity assembled again every
  // step must be the one the uninterrupted run had
  expect_resume_reproduces(
      std::string(CARENA_SOURCE_DIR) + "/tests/flow/cases/restart_overset_towed.toml",
      "overset_towed");
}

TEST(FlowRestart, SigkilledRunOfABodyMovedByTheFlowResumesBitForBit) {
  // the body's state, the pose its grid was placed at, the integrator's history and the grid's
  // velocities kept for its acceleration must be in the checkpoint (restoring the grid's
  // velocities as zeros made this test fail, checked by hand on 2026-12-23); the checkpoint
  // compared holds the body's state, and bodies.csv must equal the whole run's
  expect_resume_reproduces(
      std::string(CARENA_SOURCE_DIR) + "/tests/flow/cases/restart_overset_body.toml",
      "overset_body", {"body/state", "body/pose", "body/integrator", "body/grid_nu"});
}

/// A value from summary.json ("key": {"value": v, ...}); NaN when absent.
double summary_value(const fs::path& file, const std::string& key) {
  const std::string text = file_text(file);
  const std::string head = "\"" + key + "\": {\"value\": ";
  const auto at = text.find(head);
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + head.size()));
}

TEST(FlowRestart, LaggedAssemblyOfABodyMovedByTheFlowGivesTheDirectResultBitForBit) {
  // The body of the previous test: its pose at t + dt is known only once the step to t is
  // done, so the lagged assembly runs for a forecast pose (quadratic in time from the last three
  // placements) and is then reweighted at the pose the step has (overset::reweight). Where the
  // classification agrees, that is the direct assembly bit for bit: the last checkpoint (fields,
  // body state) and bodies.csv equal those of the run assembled directly every step.
  const std::string file =
      std::string(CARENA_SOURCE_DIR) + "/tests/flow/cases/restart_overset_body.toml";
  const fs::path root =
      fs::path(CARENA_BINARY_DIR) / "test-output" / "flow-restart" / "lagged_body";
  fs::remove_all(root);
  const fs::path lagged = root / "lagged", direct = root / "direct";
  ASSERT_EQ(wait_for(spawn(run_args(lagged, false, file))), 0);
  auto args = run_args(direct, false, file);
  args.insert(args.end(), {"--set", "flow.overset.lagged=false"});
  ASSERT_EQ(wait_for(spawn(args)), 0);
  const auto a = io::read_latest_checkpoint(lagged / "checkpoints");
  const auto b = io::read_latest_checkpoint(direct / "checkpoints");
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->step(), 120);
  EXPECT_EQ(a->time(), b->time());
  expect_same_arrays(*a, *b);
  EXPECT_EQ(file_text(lagged / "bodies.csv"), file_text(direct / "bodies.csv"));
  // 121 assemblies: set_initial, then a step each. Lagged from step 3 (three placements make a
  // forecast) up to step 118 (the last two steps end the run, not foreseen). The impulsive
  // release makes the first steps' motion rough: 3 forecasts are refused there (measured
  // 2026-12-24; the rest of the run none); a run assembled directly every step has none lagged.
  const double hits = summary_value(lagged / "summary.json", "overset_lagged_assemblies");
  const double refused = summary_value(lagged / "summary.json", "overset_lagged_refused");
  EXPECT_GE(hits, 110.0);
  EXPECT_LE(refused, 6.0);
  // the refused steps assembled directly, as did set_initial, steps 1 and 2 and the last two
  EXPECT_EQ(summary_value(lagged / "summary.json", "overset_direct_assemblies"), 5.0 + refused);
  EXPECT_EQ(hits + 5.0 + refused, 121.0);
  EXPECT_EQ(summary_value(direct / "summary.json", "overset_lagged_assemblies"), 0.0);
  EXPECT_EQ(summary_value(direct / "summary.json", "overset_direct_assemblies"), 121.0);
}

TEST(FlowRestart, ResumeWithoutCheckpointsIsAClearError) {
  const fs::path out = fs::path(CARENA_BINARY_DIR) / "test-output" / "flow-restart" / "none";
  fs::remove_all(out);
  fs::create_directories(out);
  const int status = wait_for(spawn(run_args(out, true)));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0);
}

}  // namespace
}  // namespace carena
