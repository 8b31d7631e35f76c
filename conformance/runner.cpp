// utahgl conformance suite: the runner.
//
//   conformance-runner --utahgl <exe> --mesa <exe> --out <dir> [--scene NAME | --all]
//                      [--report] [--jobs N] [--exit-zero]
//
// For each scene: render it with both drivers (utahgl's and Mesa's, the reference), compare
// the RGBA8 images and print one table row. A scene passes when at least 99.9% of its pixels
// are within 2 levels on every channel and it has no real coverage mismatch. A coverage
// mismatch is a pixel where exactly one of the two images shows the scene's background. It is
// an edge mismatch (listed, not a failure) when the utahgl render, moved by 1/256 pixel in any
// of the 8 directions (UTAHGL_DEBUG_SUBPIXEL_SHIFT="dx,dy"), changes that pixel's coverage:
// the pixel centre lies within 1/256 pixel of an edge. Scenes with a documented deviation are
// reported but never fail. The exit status is 1 when a scene failed (0 with --exit-zero), 2 on
// usage errors.
//
// With --report, <dir>/index.html shows every scene's table row, description, deviation and
// the utahgl, Mesa and amplified difference images side by side.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using OIIO::ImageBuf;
using OIIO::ImageSpec;
using OIIO::ROI;
using OIIO::TypeDesc;
namespace IBA = OIIO::ImageBufAlgo;

constexpr double kPassFraction = 0.999;  // of pixels within 2 levels
constexpr int kTimeoutSeconds = 60;      // per driver process

// ---------------------------------------------------------------------------------------------
// Processes

struct Job {
  std::vector<std::string> argv;
  std::string log_path;  // stdout and stderr of the child
  std::string env;       // "NAME=value" added to the environment, or empty
  int status = -1;       // exit status; 128 + signal; -1 could not start; -2 timeout
  pid_t pid = -1;
  std::chrono::steady_clock::time_point start;
};

extern "C" char **environ;

// Everything the child needs is built before fork(): the runner has threads (OpenImageIO's
// pool), so the child may only make async-signal-safe calls before execve().
void start(Job &job) {
  std::vector<std::string> env_strings;
  std::string name = job.env.substr(0, job.env.find('='));
  for (char **e = environ; *e; ++e) {
    if (job.env.empty() || std::strncmp(*e, (name + "=").c_str(), name.size() + 1) != 0) {
      env_strings.emplace_back(*e);
    }
  }
  if (!job.env.empty()) env_strings.push_back(job.env);
  std::vector<char *> envp, args;
  for (auto &e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  for (auto &a : job.argv) args.push_back(a.data());
  args.push_back(nullptr);
  const std::string error = "cannot execute " + job.argv[0] + "\n";

  job.start = std::chrono::steady_clock::now();
  job.pid = fork();
  if (job.pid == 0) {
    int fd = open(job.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    execve(args[0], args.data(), envp.data());
    ssize_t ignored = write(STDERR_FILENO, error.data(), error.size());
    (void)ignored;
    _exit(127);
  }
}

// Runs the jobs, at most `parallel` at once; fills in each job's status.
void run_all(std::vector<Job> &jobs, int parallel) {
  size_t next = 0, running = 0;
  std::vector<Job *> active;
  while (next < jobs.size() || !active.empty()) {
    while (next < jobs.size() && active.size() < static_cast<size_t>(parallel)) {
      start(jobs[next]);
      if (jobs[next].pid < 0) {
        jobs[next].status = -1;
      } else {
        active.push_back(&jobs[next]);
      }
      ++next;
    }
    running = active.size();
    for (auto it = active.begin(); it != active.end();) {
      Job &job = **it;
      int st = 0;
      pid_t r = waitpid(job.pid, &st, WNOHANG);
      if (r == job.pid) {
        job.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        it = active.erase(it);
        continue;
      }
      if (std::chrono::steady_clock::now() - job.start > std::chrono::seconds(kTimeoutSeconds)) {
        kill(job.pid, SIGKILL);
        waitpid(job.pid, &st, 0);
        job.status = -2;
        it = active.erase(it);
        continue;
      }
      ++it;
    }
    if (active.size() == running && !active.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
}

std::string describe_status(int status) {
  if (status == 0) return "ok";
  if (status == -1) return "could not start";
  if (status == -2) return "timed out after " + std::to_string(kTimeoutSeconds) + " s";
  if (status == 3) return "GL error (exit 3)";
  if (status > 128) return "killed by signal " + std::to_string(status - 128);
  return "exit status " + std::to_string(status);
}

std::string read_text(const std::string &path, size_t limit = 1 << 20) {
  std::ifstream in(path, std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (s.size() > limit) s.resize(limit);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Scenes and images

struct SceneInfo {
  std::string name, format, description, deviation;
  int width = 0, height = 0, depth_bits = 0;
  std::array<uint8_t, 4> background{};
};

std::vector<std::string> split(const std::string &s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::optional<std::vector<SceneInfo>> parse_describe(const std::string &text) {
  std::vector<SceneInfo> scenes;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto f = split(line, '\t');
    if (f.size() != 8) return std::nullopt;
    SceneInfo s;
    s.name = f[0];
    s.width = std::atoi(f[1].c_str());
    s.height = std::atoi(f[2].c_str());
    auto bg = split(f[3], ',');
    if (bg.size() != 4) return std::nullopt;
    for (int i = 0; i < 4; ++i) s.background[i] = static_cast<uint8_t>(std::atoi(bg[i].c_str()));
    s.format = f[4];
    s.depth_bits = std::atoi(f[5].c_str());
    s.description = f[6];
    s.deviation = f[7];
    scenes.push_back(s);
  }
  return scenes;
}

// An RGBA8 image, top row first (as ImageBuf and as image files have it).
struct Image {
  int w = 0, h = 0;
  std::vector<uint8_t> px;
  const uint8_t *at(int x, int y) const { return &px[(static_cast<size_t>(y) * w + x) * 4]; }
  bool covered(int x, int y, const std::array<uint8_t, 4> &bg) const {
    return std::memcmp(at(x, y), bg.data(), 4) != 0;
  }
};

// Reads the drivers' raw file ("UTAHGLRAW w h\n", RGBA8 bottom row first) via an ImageBuf.
std::optional<Image> read_raw(const std::string &path, std::string *error) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int w = 0, h = 0;
  if (!(in >> magic >> w >> h) || magic != "UTAHGLRAW" || w <= 0 || h <= 0 || in.get() != '\n') {
    *error = "no image (bad or missing " + fs::path(path).filename().string() + ")";
    return std::nullopt;
  }
  std::vector<uint8_t> raw(static_cast<size_t>(w) * h * 4);
  if (!in.read(reinterpret_cast<char *>(raw.data()), static_cast<std::streamsize>(raw.size()))) {
    *error = "truncated image " + fs::path(path).filename().string();
    return std::nullopt;
  }
  ImageSpec spec(w, h, 4, TypeDesc::UINT8);
  ImageBuf bottom_first(spec, raw.data());
  ImageBuf top_first = IBA::flip(bottom_first);
  Image img;
  img.w = w;
  img.h = h;
  img.px.resize(raw.size());
  top_first.get_pixels(top_first.roi(), TypeDesc::UINT8, img.px.data());
  return img;
}

ImageBuf to_imagebuf(const Image &img) {
  ImageBuf buf(ImageSpec(img.w, img.h, 4, TypeDesc::UINT8));
  buf.set_pixels(buf.roi(), TypeDesc::UINT8, img.px.data());
  return buf;
}

// ---------------------------------------------------------------------------------------------
// Comparison

struct Mismatch {
  int x, y;  // top-left origin, as in the images
  bool edge;
};

struct Result {
  SceneInfo scene;
  std::string verdict;  // PASS, FAIL, DEVIATION
  std::vector<std::string> notes;
  bool have_images = false;  // both images, compared
  bool have_mesa = false;    // at least the reference
  Image utahgl, mesa;
  double identical = 0, within1 = 0, within2 = 0;
  int max_diff = 0;
  std::vector<Mismatch> mismatches;
  int edge = 0, real = 0;
};

void compare(Result &r) {
  const Image &a = r.utahgl, &b = r.mesa;
  // Per-channel |a - b| with ImageBufAlgo, then the maximum over channels per pixel.
  ImageBuf diff = IBA::maxchan(IBA::absdiff(to_imagebuf(a), to_imagebuf(b)));
  std::vector<uint8_t> d(static_cast<size_t>(a.w) * a.h);
  diff.get_pixels(diff.roi(), TypeDesc::UINT8, d.data());
  size_t n0 = 0, n1 = 0, n2 = 0;
  for (uint8_t v : d) {
    n0 += v == 0;
    n1 += v <= 1;
    n2 += v <= 2;
    r.max_diff = std::max(r.max_diff, static_cast<int>(v));
  }
  double n = static_cast<double>(d.size());
  r.identical = n0 / n;
  r.within1 = n1 / n;
  r.within2 = n2 / n;
  for (int y = 0; y < a.h; ++y) {
    for (int x = 0; x < a.w; ++x) {
      if (a.covered(x, y, r.scene.background) != b.covered(x, y, r.scene.background)) {
        r.mismatches.push_back({x, y, false});
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Report

std::string html_escape(const std::string &s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Percentages never round up to 100 unless every pixel qualifies.
std::string percent(double fraction) {
  double p = std::floor(fraction * 100000.0) / 1000.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", p);
  return buf;
}

int upscale_factor(int w, int h) { return std::clamp(400 / std::max(w, h), 2, 4); }

bool write_png(const ImageBuf &src, const std::string &path, int k) {
  ROI roi(0, src.spec().width * k, 0, src.spec().height * k, 0, 1, 0, src.nchannels());
  ImageBuf big = IBA::resample(src, /*interpolate=*/false, roi);
  return big.write(path);
}

void write_images(const Result &r, const fs::path &dir) {
  int k = upscale_factor(r.mesa.w, r.mesa.h);
  // Colour images without alpha (alpha differences still count in the metrics and diff).
  for (const auto &[img, tag] : {std::pair{&r.utahgl, "utahgl"}, std::pair{&r.mesa, "mesa"}}) {
    if (img->px.empty()) continue;
    ImageBuf rgb = IBA::channels(to_imagebuf(*img), 3, {0, 1, 2});
    write_png(rgb, (dir / (r.scene.name + "." + tag + ".png")).string(), k);
  }
  if (!r.have_images) return;
  // |a - b| x 32 (max over channels, as grey), coverage mismatches in colour.
  ImageBuf diff =
      IBA::mul(IBA::maxchan(IBA::absdiff(to_imagebuf(r.utahgl), to_imagebuf(r.mesa))), 32.0f);
  diff = IBA::channels(diff, 3, {0, 0, 0});
  for (const Mismatch &m : r.mismatches) {
    const float real[3] = {1.0f, 0.0f, 0.0f}, edge[3] = {1.0f, 1.0f, 0.0f};
    diff.setpixel(m.x, m.y, m.edge ? edge : real, 3);
  }
  write_png(diff, (dir / (r.scene.name + ".diff.png")).string(), k);
}

const char *kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; background: #fafafa; color: #222; }
table { border-collapse: collapse; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 2px 8px; text-align: right; }
td.name, th.name { text-align: left; font-family: monospace; }
.PASS { background: #d8f5d8; } .FAIL { background: #f8d0d0; } .DEVIATION { background: #f8ecc0; }
section { margin: 2em 0; padding-top: 1em; border-top: 2px solid #ddd; }
figure { display: inline-block; margin: 0 1em 1em 0; vertical-align: top; }
figure img { image-rendering: pixelated; border: 1px solid #999; }
figcaption { font-size: 0.85em; text-align: center; }
.deviation { background: #fff4d0; padding: 0.5em; }
.note { color: #a00; }
code { font-size: 0.9em; }
)";

void write_report(const std::vector<Result> &results, const fs::path &dir, int passed, int failed) {
  std::ofstream html(dir / "index.html");
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>utahgl conformance"
       << "</title><style>" << kStyle << "</style></head><body>\n"
       << "<h1>utahgl conformance: utahgl vs Mesa</h1>\n"
       << "<p>" << passed << " passed, " << failed << " failed. A scene passes when at least "
       << "99.9% of its pixels are within 2 levels (of 255, on every channel) of Mesa's and no "
       << "pixel's coverage differs away from an edge. Difference images show |utahgl - Mesa| "
       << "&times; 32 (largest channel) in grey; coverage mismatches within 1/256 pixel of an "
       << "edge in <b style=\"color:#cc0\">yellow</b>, real ones in "
       << "<b style=\"color:#d00\">red</b>. Images are enlarged with nearest filtering.</p>\n"
       << "<table><tr><th class=\"name\">scene</th><th>identical %</th><th>&le;1 %</th>"
       << "<th>&le;2 %</th><th>max diff</th><th>edge</th><th>real</th><th>result</th></tr>\n";
  for (const Result &r : results) {
    html << "<tr class=\"" << r.verdict << "\"><td class=\"name\"><a href=\"#" << r.scene.name
         << "\">" << r.scene.name << "</a></td>";
    if (r.have_images) {
      html << "<td>" << percent(r.identical) << "</td><td>" << percent(r.within1) << "</td><td>"
           << percent(r.within2) << "</td><td>" << r.max_diff << "</td><td>" << r.edge
           << "</td><td>" << r.real << "</td>";
    } else {
      html << "<td colspan=\"6\">no comparison</td>";
    }
    html << "<td>" << r.verdict << "</td></tr>\n";
  }
  html << "</table>\n";
  for (const Result &r : results) {
    const SceneInfo &s = r.scene;
    html << "<section id=\"" << s.name << "\"><h2 class=\"" << r.verdict << "\">" << s.name
         << " &mdash; " << r.verdict << "</h2>\n<p>" << html_escape(s.description) << "</p>\n"
         << "<p><small>" << s.width << "&times;" << s.height << ", OSMESA_" << s.format << ", "
         << s.depth_bits << "-bit depth, background rgba(" << int(s.background[0]) << ", "
         << int(s.background[1]) << ", " << int(s.background[2]) << ", " << int(s.background[3])
         << ")</small></p>\n";
    if (!s.deviation.empty()) {
      html << "<p class=\"deviation\"><b>Documented deviation:</b> " << html_escape(s.deviation)
           << "</p>\n";
    }
    for (const std::string &n : r.notes) html << "<p class=\"note\">" << html_escape(n) << "</p>\n";
    if (r.have_mesa && !r.have_images) {
      int k = upscale_factor(s.width, s.height);
      html << "<figure><img src=\"" << s.name << ".mesa.png\" width=\"" << s.width * k
           << "\" height=\"" << s.height * k
           << "\" alt=\"mesa\"><figcaption>Mesa (reference)</figcaption></figure>\n";
    }
    if (r.have_images) {
      html << "<p>identical " << percent(r.identical) << "%, within 1 level " << percent(r.within1)
           << "%, within 2 levels " << percent(r.within2) << "%, largest difference " << r.max_diff
           << "; coverage mismatches: " << r.edge << " at edges, " << r.real << " real.</p>\n";
      int k = upscale_factor(s.width, s.height);
      for (const char *tag : {"utahgl", "mesa", "diff"}) {
        html << "<figure><img src=\"" << s.name << "." << tag << ".png\" width=\"" << s.width * k
             << "\" height=\"" << s.height * k << "\" alt=\"" << tag << "\"><figcaption>"
             << (std::strcmp(tag, "diff") == 0   ? "|utahgl &minus; Mesa| &times; 32"
                 : std::strcmp(tag, "mesa") == 0 ? "Mesa (reference)"
                                                 : "utahgl")
             << "</figcaption></figure>\n";
      }
      if (!r.mismatches.empty()) {
        html << "<p><small>Coverage mismatches (x, y in window coordinates, origin bottom "
             << "left): ";
        size_t shown = 0;
        for (const Mismatch &m : r.mismatches) {
          if (shown++ == 200) {
            html << "&hellip;";
            break;
          }
          html << "(" << m.x << ", " << s.height - 1 - m.y << (m.edge ? " edge" : " <b>real</b>")
               << ") ";
        }
        html << "</small></p>\n";
      }
    }
    html << "</section>\n";
  }
  html << "</body></html>\n";
}

// ---------------------------------------------------------------------------------------------

struct Options {
  std::string utahgl, mesa, out, scene;
  bool all = false, report = false, exit_zero = false;
  int jobs = 2;
};

int usage(const char *argv0) {
  std::fprintf(stderr,
               "usage: %s --utahgl <exe> --mesa <exe> --out <dir> [--scene NAME | --all] "
               "[--report] [--jobs N] [--exit-zero]\n",
               argv0);
  return 2;
}

std::string absolute(const std::string &p) { return fs::absolute(p).string(); }

Result run_scene(const Options &opt, const SceneInfo &scene, const fs::path &dir) {
  Result r;
  r.scene = scene;
  const std::string base = (dir / scene.name).string();
  std::vector<Job> jobs(2);
  jobs[0].argv = {opt.utahgl, scene.name, base + ".utahgl.raw"};
  jobs[0].log_path = base + ".utahgl.log";
  jobs[1].argv = {opt.mesa, scene.name, base + ".mesa.raw"};
  jobs[1].log_path = base + ".mesa.log";
  fs::remove(base + ".utahgl.raw");
  fs::remove(base + ".mesa.raw");
  run_all(jobs, opt.jobs);

  bool ok = true;
  std::string err;
  if (jobs[1].status != 0) {
    r.notes.push_back("Mesa reference: " + describe_status(jobs[1].status) + ". " +
                      read_text(jobs[1].log_path, 2000));
  }
  if (jobs[0].status != 0) {
    r.notes.push_back("utahgl: " + describe_status(jobs[0].status) + ". " +
                      read_text(jobs[0].log_path, 2000));
    ok = false;
  }
  auto mesa = read_raw(base + ".mesa.raw", &err);
  if (!mesa) {
    r.notes.push_back("Mesa reference: " + err);
    ok = false;
  }
  auto utahgl = read_raw(base + ".utahgl.raw", &err);
  if (!utahgl) {
    r.notes.push_back("utahgl: " + err);
    ok = false;
  }
  if (mesa && utahgl && (mesa->w != utahgl->w || mesa->h != utahgl->h)) {
    r.notes.push_back("image sizes differ: utahgl " + std::to_string(utahgl->w) + "x" +
                      std::to_string(utahgl->h) + ", Mesa " + std::to_string(mesa->w) + "x" +
                      std::to_string(mesa->h));
    ok = false;
    utahgl.reset();
  }
  if (jobs[1].status != 0) ok = false;  // a reference that raised a GL error is a scene bug
  if (mesa) {
    r.have_mesa = true;
    r.mesa = std::move(*mesa);
  }
  if (r.have_mesa && utahgl) {
    r.have_images = true;
    r.utahgl = std::move(*utahgl);
    compare(r);
  }

  // Classify coverage mismatches by re-rendering utahgl moved by 1/256 pixel, a few shifts at
  // a time, until every mismatch is known to be at an edge or all 8 shifts are done.
  if (r.have_images && !r.mismatches.empty()) {
    std::vector<Job> shifts;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        std::string tag = std::to_string(dx) + "," + std::to_string(dy);
        Job j;
        j.argv = {opt.utahgl, scene.name, base + ".shift" + tag + ".raw"};
        j.log_path = j.argv[2] + ".log";
        j.env = "UTAHGL_DEBUG_SUBPIXEL_SHIFT=" + tag;
        shifts.push_back(j);
      }
    }
    int usable = 0, done = 0;
    for (size_t first = 0; first < shifts.size(); first += static_cast<size_t>(opt.jobs)) {
      std::vector<Job> batch(
          shifts.begin() + static_cast<std::ptrdiff_t>(first),
          shifts.begin() + static_cast<std::ptrdiff_t>(std::min(shifts.size(), first + opt.jobs)));
      run_all(batch, opt.jobs);
      for (Job &j : batch) {
        ++done;
        auto shifted = read_raw(j.argv[2], &err);
        fs::remove(j.argv[2]);
        fs::remove(j.log_path);
        if (!shifted || shifted->w != r.utahgl.w || shifted->h != r.utahgl.h) continue;
        ++usable;
        for (Mismatch &m : r.mismatches) {
          if (shifted->covered(m.x, m.y, scene.background) !=
              r.utahgl.covered(m.x, m.y, scene.background)) {
            m.edge = true;
          }
        }
      }
      if (std::all_of(r.mismatches.begin(), r.mismatches.end(),
                      [](const Mismatch &m) { return m.edge; })) {
        break;
      }
    }
    if (usable < done) {
      r.notes.push_back("only " + std::to_string(usable) + " of " + std::to_string(done) +
                        " sub-pixel shifted renders succeeded");
    }
  }
  for (const Mismatch &m : r.mismatches) (m.edge ? r.edge : r.real)++;

  bool pass = ok && r.have_images && r.within2 >= kPassFraction && r.real == 0;
  if (!scene.deviation.empty() && r.have_images && jobs[0].status == 0) {
    r.verdict = "DEVIATION";
  } else {
    r.verdict = pass ? "PASS" : "FAIL";
  }
  return r;
}

void print_header() {
  std::printf("%-34s %9s %9s %9s %5s %5s %5s  %s\n", "scene", "ident%", "<=1%", "<=2%", "max",
              "edge", "real", "result");
}

void print_row(const Result &r) {
  if (r.have_images) {
    std::printf("%-34s %9s %9s %9s %5d %5d %5d  %s\n", r.scene.name.c_str(),
                percent(r.identical).c_str(), percent(r.within1).c_str(),
                percent(r.within2).c_str(), r.max_diff, r.edge, r.real, r.verdict.c_str());
  } else {
    std::printf("%-34s %9s %9s %9s %5s %5s %5s  %s\n", r.scene.name.c_str(), "-", "-", "-", "-",
                "-", "-", r.verdict.c_str());
  }
  for (const std::string &n : r.notes) {
    std::string line = n.substr(0, n.find('\n'));
    std::printf("    %s\n", line.c_str());
  }
  if (r.verdict == "DEVIATION") std::printf("    deviation: %s\n", r.scene.deviation.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char **argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string &dst) {
      if (i + 1 >= argc) return false;
      dst = argv[++i];
      return true;
    };
    if (a == "--utahgl") {
      if (!value(opt.utahgl)) return usage(argv[0]);
    } else if (a == "--mesa") {
      if (!value(opt.mesa)) return usage(argv[0]);
    } else if (a == "--out") {
      if (!value(opt.out)) return usage(argv[0]);
    } else if (a == "--scene") {
      if (!value(opt.scene)) return usage(argv[0]);
    } else if (a == "--jobs") {
      std::string j;
      if (!value(j)) return usage(argv[0]);
      opt.jobs = std::max(1, std::atoi(j.c_str()));
    } else if (a == "--all") {
      opt.all = true;
    } else if (a == "--report") {
      opt.report = true;
    } else if (a == "--exit-zero") {
      opt.exit_zero = true;
    } else {
      return usage(argv[0]);
    }
  }
  if (opt.utahgl.empty() || opt.mesa.empty() || opt.out.empty() || opt.all == !opt.scene.empty()) {
    return usage(argv[0]);
  }
  opt.utahgl = absolute(opt.utahgl);
  opt.mesa = absolute(opt.mesa);
  fs::path dir = opt.out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) {
    std::fprintf(stderr, "cannot create %s\n", opt.out.c_str());
    return 2;
  }

  // Scene metadata: both drivers are built from the same tables; ask utahgl's first (it
  // starts faster), Mesa's if that fails. The file is per process: ctest runs several
  // runners on one directory at once.
  std::optional<std::vector<SceneInfo>> scenes;
  int describe_status_code = 0;
  for (const std::string &exe : {opt.utahgl, opt.mesa}) {
    std::vector<Job> describe(1);
    describe[0].argv = {exe, "--describe"};
    describe[0].log_path = (dir / (".scenes." + std::to_string(getpid()) + ".tsv")).string();
    run_all(describe, 1);
    describe_status_code = describe[0].status;
    if (describe[0].status == 0) scenes = parse_describe(read_text(describe[0].log_path));
    fs::remove(describe[0].log_path, ec);
    if (scenes && !scenes->empty()) break;
  }
  if (!scenes || scenes->empty()) {
    std::fprintf(stderr, "%s --describe failed (%s)\n", opt.mesa.c_str(),
                 describe_status(describe_status_code).c_str());
    return 2;
  }
  std::vector<SceneInfo> selected;
  for (const SceneInfo &s : *scenes) {
    if (opt.all || s.name == opt.scene) selected.push_back(s);
  }
  if (selected.empty()) {
    std::fprintf(stderr, "unknown scene '%s' (see %s --list)\n", opt.scene.c_str(),
                 opt.mesa.c_str());
    return 2;
  }

  print_header();
  std::vector<Result> results;
  int passed = 0, failed = 0, deviations = 0;
  for (const SceneInfo &s : selected) {
    Result r = run_scene(opt, s, dir);
    print_row(r);
    if (r.verdict == "FAIL") {
      ++failed;
    } else {
      ++passed;
      deviations += r.verdict == "DEVIATION";
    }
    if (opt.report && r.have_mesa) write_images(r, dir);
    // Keep memory small: the report needs only the metrics from here on.
    r.utahgl.px.clear();
    r.mesa.px.clear();
    results.push_back(std::move(r));
  }
  if (opt.report) {
    write_report(results, dir, passed, failed);
    std::printf("report: %s\n", (fs::absolute(dir) / "index.html").string().c_str());
  }
  if (deviations > 0) std::printf("%d of the passed are documented deviations\n", deviations);
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 || opt.exit_zero ? 0 : 1;
}
