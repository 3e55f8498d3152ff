#include "core/runner.hpp"

#include <fmt/format.h>

#include <chrono>

#include "core/case.hpp"
#include "core/error.hpp"
#include "core/job.hpp"
#include "core/log.hpp"
#include "core/process.hpp"
#include "core/schema.hpp"
#include "core/summary.hpp"
#include "core/timers.hpp"

namespace carena {

namespace {
const bool declared = SchemaRegistry::instance().add(
    SectionSchema("case", "What the case is and which job `carena run` performs.")
        .add(KeySpec::string("name", "", "case name (default: the file name without .toml)"))
        .add(KeySpec::string("job", "", "job to run (see `carena --help` for the list)").required())
        .add(KeySpec::string("description", "", "free text describing the case")));
}  // namespace

std::unique_ptr<Job> prepare_job(Case& config) {
  Section c = config.section("case");
  const std::string name = c.string("job");
  if (!JobRegistry::instance().contains(name)) {
    c.fail("job", JobRegistry::instance().unknown_message(name));
  }
  auto job = JobRegistry::instance().create(name);
  job->setup(config);
  return job;
}

std::filesystem::path choose_output_folder(const std::filesystem::path& requested, bool resume,
                                           bool overwrite) {
  namespace fs = std::filesystem;
  auto usable = [](const fs::path& p) { return !fs::exists(p) || fs::is_empty(p); };
  if (resume) {
    if (!fs::exists(requested)) {
      throw Error(fmt::format("--resume: output folder {} does not exist", requested.string()));
    }
    return requested;
  }
  if (overwrite || usable(requested)) return requested;
  for (int n = 1; n < 10000; ++n) {
    fs::path candidate = requested.string() + fmt::format(".{}", n);
    if (usable(candidate)) {
      log().warn("output folder {} holds results; writing to {} instead (--overwrite to reuse it)",
                 requested.string(), candidate.string());
      return candidate;
    }
  }
  throw Error(fmt::format("no free output folder beside {}", requested.string()));
}

std::filesystem::path run_case(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Case config = Case::from_file(options.case_file, options.overrides);
  auto job = prepare_job(config);
  const std::string name = config.name();
  const std::filesystem::path requested =
      options.output.empty() ? std::filesystem::path("results") / name : options.output;
  // Rank 0 chooses the folder and writes the run's files; the other ranks follow its choice.
  const ProcessGroup& group = process_group();
  std::filesystem::path output;
  if (group.writer()) {
    output = choose_output_folder(requested, options.resume, options.overwrite);
    std::filesystem::create_directories(output);
    add_log_file(output / "carena.log");
    write_file_atomically(output / "case.effective.toml", config.effective_toml());
  }
  output = group.share(output.string());
  log().info("case {} ({}), job {}, output {}", name, options.case_file.string(),
             config.section("case").string("job"), output.string());

  Summary summary;
  summary.set_case(name, config.hash());
  Timers timers;
  RunContext ctx{output, options.resume, summary, timers, group.writer()};
  job->run(ctx);

  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.set_wall_time(wall);
  if (group.writer()) summary.write(output / "summary.json");
  if (!timers.records().empty()) log().info("stage timers:\n{}", timers.report());
  log().info("done in {:.3f} s; results in {}", wall, output.string());
  return output;
}

}  // namespace carena
