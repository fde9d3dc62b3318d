#include "tools/sweep/plot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "components/kernel/error.h"
#include "components/kernel/output_file.h"

namespace tactus::plot {
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";  // gnuplot's undefined value
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// `s` with its control bytes as spaces: a script line or a comment cannot hold a newline.
std::string one_line(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return out;
}

bool has_errors(const Series& s) {
  return !s.low.empty();
}

// kBoxes: the bar width, or the smallest distance between two x values when it is 0.
double box_width(const Series& s) {
  if (s.box_width > 0) return s.box_width;
  std::vector<double> xs = s.x;
  std::sort(xs.begin(), xs.end());
  double w = 0;
  for (size_t i = 1; i < xs.size(); ++i)
    if (xs[i] > xs[i - 1] && (w == 0 || xs[i] - xs[i - 1] < w)) w = xs[i] - xs[i - 1];
  return w > 0 ? w : 1;
}

// "using ... with ..." for a series in the data file's layout: x y [low high] [width].
std::string plot_style(const Series& s) {
  using S = Series::Style;
  const bool err = has_errors(s);
  char x[48] = "1";
  if (s.dodge != 0) std::snprintf(x, sizeof x, "($1%+.6g)", s.dodge);
  const std::string using_ = std::string("using ") + x + (err ? ":2:3:4" : ":2");
  switch (s.style) {
    case S::kBoxes:
      return using_ + (err ? ":5 with boxerrorbars" : ":3 with boxes");
    case S::kPoints:
      return using_ + (err ? " with yerrorbars" : " with points");
    case S::kLines:
      return using_ + (err ? " with yerrorlines" : " with lines");
    case S::kLinesPoints:
      break;
  }
  return using_ + (err ? " with yerrorlines" : " with linespoints");
}

void check(const Series& s) {
  if (s.y.size() != s.x.size() ||
      (has_errors(s) && (s.low.size() != s.x.size() || s.high.size() != s.x.size())))
    throw std::invalid_argument("plot series '" + s.title + "': x, y, low and high differ in size");
}

void write_file(const std::string& path, const std::string& text, const std::string& what) {
  OutputFile f(path, OutputFile::Mode::kWhole, what);
  f.append(text);
  f.close();
}

}  // namespace

Bins bins_for(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("a histogram of no values");
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const bool integers =
      std::all_of(values.begin(), values.end(), [](double v) { return v == std::floor(v); });
  if (integers && *hi - *lo <= 60) return {*lo - 0.5, 1, static_cast<int>(*hi - *lo) + 1};
  if (*hi == *lo) return {*lo - 0.5, 1, 1};
  const int count = static_cast<int>(std::ceil(std::log2(static_cast<double>(values.size())))) + 1;
  return {*lo, (*hi - *lo) / count, count};
}

Series histogram(const std::vector<double>& values, const Bins& bins, std::string title) {
  Series s;
  s.title = std::move(title);
  s.style = Series::Style::kBoxes;
  s.box_width = bins.width;
  s.y.assign(bins.count, 0);
  for (int i = 0; i < bins.count; ++i) s.x.push_back(bins.first + (i + 0.5) * bins.width);
  for (const double v : values) {
    const double at = std::floor((v - bins.first) / bins.width);
    s.y[static_cast<size_t>(std::clamp(at, 0.0, bins.count - 1.0))] += 1;
  }
  return s;
}

std::string gnuplot_quote(std::string_view s) {
  std::string out = "'";
  for (const char c : one_line(s)) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gnuplot_data(const Figure& fig) {
  std::string out;
  int block = 0;
  for (const Series& s : fig.series) {
    check(s);
    if (s.x.empty()) continue;
    if (block++ > 0) out += "\n\n";
    out += "# " + std::to_string(block - 1) + (s.title.empty() ? "" : ": " + one_line(s.title)) +
           "\n# x y" + (has_errors(s) ? " low high" : "") +
           (s.style == Series::Style::kBoxes ? " width" : "") + "\n";
    const double width = box_width(s);
    for (size_t i = 0; i < s.x.size(); ++i) {
      out += number(s.x[i]) + " " + number(s.y[i]);
      if (has_errors(s)) out += " " + number(s.low[i]) + " " + number(s.high[i]);
      if (s.style == Series::Style::kBoxes) out += " " + number(width);
      out += "\n";
    }
  }
  if (block == 0) throw std::invalid_argument("plot '" + fig.title + "': no series has a point");
  return out;
}

std::string gnuplot_script(const Figure& fig, const std::string& name) {
  std::string g = "# " + name + ".gp, written by tactus (" + fig.doc + ").\n# Restyle " +
                  "it and run `gnuplot " + name + ".gp` in this folder:\n# it reads " + name +
                  ".dat and writes " + name + ".png.\n";
  g += "set encoding utf8\n";
  g += "set terminal pngcairo size " + std::to_string(fig.width_px) + "," +
       std::to_string(fig.height_px) + " noenhanced font 'sans,10'\n";
  g += "set output " + gnuplot_quote(name + ".png") + "\n";
  if (!fig.title.empty()) g += "set title " + gnuplot_quote(fig.title) + "\n";
  const std::pair<const Axis*, const char*> axes[] = {{&fig.x, "x"}, {&fig.y, "y"}};
  for (const auto& [axis, a] : axes) {
    if (!axis->text().empty())
      g += std::string("set ") + a + "label " + gnuplot_quote(axis->text()) + "\n";
    if (axis->min || axis->max)
      g += std::string("set ") + a + "range [" + (axis->min ? number(*axis->min) : "*") + ":" +
           (axis->max ? number(*axis->max) : "*") + "]\n";
    if (!axis->tics.empty()) {
      g += std::string("set ") + a + "tics (";
      for (size_t i = 0; i < axis->tics.size(); ++i)
        g += (i ? ", " : "") + gnuplot_quote(axis->tics[i].second) + " " +
             number(axis->tics[i].first);
      g += ")\n";
    }
  }
  // left, right, top, bottom: only the ends taken from the data.
  const auto pad = [](const Axis& a, const std::optional<double>& end) {
    return "graph " + number(end ? 0 : a.pad);
  };
  g += "set offsets " + pad(fig.x, fig.x.min) + ", " + pad(fig.x, fig.x.max) + ", " +
       pad(fig.y, fig.y.max) + ", " + pad(fig.y, fig.y.min) + "\n";
  g += "set grid\nset style fill transparent solid 0.5 border\n";
  const bool legend = std::any_of(fig.series.begin(), fig.series.end(),
                                  [](const Series& s) { return !s.title.empty(); });
  g += legend ? "set key outside right top\n" : "set key off\n";
  for (const Mark& m : fig.marks) {
    g += "set arrow from first " + number(m.x) + ", graph 0 to first " + number(m.x) +
         ", graph 1 nohead dashtype 2 linecolor 'gray40'\n";
    if (!m.label.empty())
      g += "set label " + gnuplot_quote(m.label) + " at first " + number(m.x) +
           ", graph 1 left offset character 0.3, character -1 front\n";
  }
  g += "plot ";
  int block = 0;
  for (const Series& s : fig.series) {
    if (s.x.empty()) continue;
    if (block > 0) g += ", \\\n     ";
    g += gnuplot_quote(name + ".dat") + " index " + std::to_string(block++) + " " + plot_style(s) +
         " " + (s.title.empty() ? "notitle" : "title " + gnuplot_quote(s.title));
  }
  return g + "\n";
}

void require_gnuplot(std::string_view who) {
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "";
  for (size_t b = 0; b <= dirs.size();) {
    size_t e = dirs.find(':', b);
    if (e == std::string_view::npos) e = dirs.size();
    const std::string dir(dirs.substr(b, e - b));
    if (::access(((dir.empty() ? "." : dir) + "/gnuplot").c_str(), X_OK) == 0) return;
    b = e + 1;
  }
  throw SpecError("gnuplot not found on PATH: " + std::string(who) +
                  "; install Debian's gnuplot-nox (apt-get install gnuplot-nox)");
}

void render(const Figure& fig, const std::string& dir, const std::string& name,
            std::string_view who) {
  require_gnuplot(who);
  const std::string data = gnuplot_data(fig);
  write_file(dir + "/" + name + ".dat", data, "plot data");
  write_file(dir + "/" + name + ".gp", gnuplot_script(fig, name), "plot script");
  int out[2];
  if (::pipe(out) != 0) throw RunError("gnuplot: cannot make a pipe");
  const pid_t pid = ::fork();
  if (pid < 0) throw RunError("gnuplot: cannot fork");
  if (pid == 0) {  // the child: gnuplot NAME.gp in DIR, its messages into the pipe
    ::dup2(out[1], 1);
    ::dup2(out[1], 2);
    ::close(out[0]);
    ::close(out[1]);
    const std::string script = name + ".gp";
    if (::chdir(dir.c_str()) == 0)
      ::execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  std::string messages;
  char buf[4096];
  for (ssize_t n; (n = ::read(out[0], buf, sizeof buf)) != 0;) {
    if (n > 0)
      messages.append(buf, static_cast<size_t>(n));
    else if (errno != EINTR)
      break;
  }
  ::close(out[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw RunError("gnuplot failed on " + dir + "/" + name + ".gp: " +
                   (messages.empty() ? "exit status " + std::to_string(status) : messages));
  if (!messages.empty())
    std::fprintf(stderr, "gnuplot on %s.gp: %s", name.c_str(), messages.c_str());
}

}  // namespace tactus::plot
