#include "io/plot.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>

#include "core/log.hpp"
#include "core/summary.hpp"

namespace carena::io {

namespace {

// The plotting script runs in /usr/bin/python3, where Debian's matplotlib lives.
constexpr const char* kScript = R"PY(
import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
spec = json.load(open(sys.argv[1]))
panels = spec["panels"]
fig, axes = plt.subplots(len(panels), 1, figsize=(8, 3.2 * len(panels)), squeeze=False)
for ax, p in zip(axes[:, 0], panels):
    for s in p["series"]:
        if s.get("c"):
            sc = ax.scatter(s["x"], s["y"], c=s["c"], s=s.get("size", 4), cmap="viridis",
                            vmin=s.get("cmin"), vmax=s.get("cmax"), linewidths=0)
            fig.colorbar(sc, ax=ax, label=s["label"])
        else:
            ax.plot(s["x"], s["y"], s["style"], label=s["label"] or None, lw=1.4, ms=4)
    ax.set_title(p["title"]); ax.set_xlabel(p["xlabel"]); ax.set_ylabel(p["ylabel"])
    ax.grid(True, alpha=0.3)
    if p["equal"]: ax.set_aspect("equal", adjustable="datalim")
    if p["invert_y"]: ax.invert_yaxis()
    if any(s["label"] and not s.get("c") for s in p["series"]): ax.legend(fontsize=8)
if spec["title"]: fig.suptitle(spec["title"])
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
)PY";

std::string numbers(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    out += i ? "," : "";
    out += std::isfinite(v[i]) ? fmt::format("{:.9g}", v[i]) : "NaN";
  }
  return out + "]";
}

std::string to_json(const std::vector<Panel>& panels, const std::string& title) {
  std::string out = fmt::format("{{\"title\": {}, \"panels\": [", json_quote(title));
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    out += fmt::format(
        "{}{{\"title\": {}, \"xlabel\": {}, \"ylabel\": {}, \"equal\": {}, \"invert_y\": {}, "
        "\"series\": [",
        p ? "," : "", json_quote(panel.title), json_quote(panel.xlabel), json_quote(panel.ylabel),
        panel.equal_axes ? "true" : "false", panel.invert_y ? "true" : "false");
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      const Series& series = panel.series[s];
      std::string colour;
      if (!series.colour.empty()) {
        colour =
            fmt::format(", \"c\": {}, \"cmin\": {:.9g}, \"cmax\": {:.9g}", numbers(series.colour),
                        series.colour_range[0], series.colour_range[1]);
      }
      out += fmt::format("{}{{\"label\": {}, \"style\": {}, \"x\": {}, \"y\": {}{}}}", s ? "," : "",
                         json_quote(series.label), json_quote(series.style), numbers(series.x),
                         numbers(series.y), colour);
    }
    out += "]}";
  }
  return out + "]}\n";
}

}  // namespace

bool plot_png(const std::filesystem::path& png, const std::vector<Panel>& panels,
              const std::string& title) {
  const std::filesystem::path data = png.string() + ".json";
  write_file_atomically(data, to_json(panels, title));
  const char* python = "/usr/bin/python3";
  if (access(python, X_OK) != 0) {
    log().warn("no {}: plot {} skipped (its data are in {})", python, png.string(), data.string());
    return false;
  }
  const std::string data_arg = data.string();
  const std::string png_arg = png.string();
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("MPLBACKEND", "Agg", 1);
    // Matplotlib writes its font cache under the home folder; keep it in /tmp if none is set.
    if (std::getenv("MPLCONFIGDIR") == nullptr) setenv("MPLCONFIGDIR", "/tmp/carena-mpl", 1);
    execl(python, "python3", "-c", kScript, data_arg.c_str(), png_arg.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    log().warn("plot {} failed (is python3-matplotlib installed?); its data are in {}",
               png.string(), data.string());
    return false;
  }
  return true;
}

}  // namespace carena::io
