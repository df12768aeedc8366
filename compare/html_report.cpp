#include "html_report.h"

#include <fcntl.h>   // AT_FDCWD
#include <signal.h>  // kill

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>  // renameat2, RENAME_EXCHANGE (glibc, _GNU_SOURCE)
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <tuple>
#include <utility>

#include "liondance/base/atomic_file.h"
#include "liondance/base/format.h"
#include "liondance/base/json.h"
#include "liondance/base/version.h"
#include "report.h"

namespace liondance::cli {
namespace {

namespace fs = std::filesystem;

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool endsWithPng(const std::string& name) {
  return name.size() >= 4 && lowercase(name.substr(name.size() - 4)) == ".png";
}

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  return out;
}

/// A relative URL of folder/file: the file name percent-encoded.
std::string url(const char* folder, const std::string& file) {
  static const char* kHex = "0123456789ABCDEF";
  std::string out = std::string(folder) + "/";
  for (const unsigned char c : file) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

std::string number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return formatShort(value);
}

std::string upper(const char* text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

/// Position in the worst-first order: missing 0, unreadable 1, mismatch 2, fail 3, warn 4, pass 5.
int severityRank(Verdict verdict) {
  switch (verdict) {
    case Verdict::kMissing:
      return 0;
    case Verdict::kUnreadable:
      return 1;
    case Verdict::kMismatch:
      return 2;
    case Verdict::kFail:
      return 3;
    case Verdict::kWarn:
      return 4;
    case Verdict::kPass:
      return 5;
  }
  return 0;
}

/// Whether the row shows side A's (B's) image: it exists and was readable.
bool showsA(const PairResult& r) {
  if (r.verdict == Verdict::kMissing) return r.pair.a_exists;
  if (r.verdict == Verdict::kUnreadable) return r.unreadable_side == 2;
  return true;
}
bool showsB(const PairResult& r) {
  if (r.verdict == Verdict::kMissing) return r.pair.b_exists;
  if (r.verdict == Verdict::kUnreadable) return false;
  return true;
}

std::string image(const std::string& src, const std::string& alt, const PairResult& r,
                  const char* cls = nullptr) {
  std::string out =
      "<img loading=\"lazy\" decoding=\"async\" src=\"" + escape(src) + "\" alt=\"" + escape(alt) + "\"";
  if (cls) out += std::string(" class=\"") + cls + "\"";
  if (r.metrics)
    out += " width=\"" + std::to_string(r.metrics->width) + "\" height=\"" +
           std::to_string(r.metrics->height) + "\"";
  return out + ">";
}

std::string figure(const char* caption, const std::string& src, const PairResult& r, bool shown,
                   const char* absent) {
  std::string out = "<figure><figcaption>" + std::string(caption) + "</figcaption>";
  if (shown)
    out +=
        "<a href=\"" + escape(src) + "\">" + image(src, std::string(caption) + " " + r.pair.name, r) + "</a>";
  else
    out += "<div class=\"absent\">" + std::string(absent) + "</div>";
  return out + "</figure>";
}

const char* kStyle = R"CSS(
:root{--pass:#2e7d32;--warn:#b26a00;--fail:#c62828;--mismatch:#6a1b9a;--unreadable:#37474f;--missing:#4e342e;
font-family:system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;color:#1d1d1f;background:#f4f4f6}
body{margin:0 auto;max-width:1500px;padding:12px 20px 40px;line-height:1.35}
h1{font-size:1.35rem;margin:.3em 0}h2{font-size:1.05rem;margin:0 0 .3em;word-break:break-all}
code{font-size:.9em;word-break:break-all}
.summary{display:flex;flex-wrap:wrap;gap:8px 24px;align-items:flex-start;background:#fff;border-radius:8px;padding:10px 14px;box-shadow:0 1px 2px #0002}
.counts span{display:inline-block;margin:2px 6px 2px 0;padding:2px 8px;border-radius:10px;color:#fff;font-weight:600}
.counts span.zero{opacity:.35}
table{border-collapse:collapse}td,th{padding:1px 8px 1px 0;text-align:left;vertical-align:top;font-variant-numeric:tabular-nums}
th{font-weight:600;color:#555}
.badge{display:inline-block;padding:1px 8px;border-radius:10px;color:#fff;font-size:.85rem;margin-right:6px;vertical-align:1px}
.v-pass .badge,.counts .pass{background:var(--pass)}.v-warn .badge,.counts .warn{background:var(--warn)}
.v-fail .badge,.counts .fail{background:var(--fail)}.v-mismatch .badge,.counts .mismatch{background:var(--mismatch)}
.v-unreadable .badge,.counts .unreadable{background:var(--unreadable)}.v-missing .badge,.counts .missing{background:var(--missing)}
.pair{background:#fff;border-radius:8px;margin:14px 0;padding:10px 14px;box-shadow:0 1px 2px #0002;border-left:6px solid var(--pass)}
.pair.v-warn{border-color:var(--warn)}.pair.v-fail{border-color:var(--fail)}.pair.v-mismatch{border-color:var(--mismatch)}
.pair.v-unreadable{border-color:var(--unreadable)}.pair.v-missing{border-color:var(--missing)}
.reason{margin:.2em 0 .5em;color:#333}
.panels{display:grid;grid-template-columns:repeat(auto-fill,minmax(260px,1fr));gap:10px}
figure{margin:0}figcaption{font-size:.85rem;color:#555;margin-bottom:2px;display:flex;gap:8px;align-items:center}
figure img{display:block;width:100%;height:auto;background:repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/16px 16px;image-rendering:auto}
.absent{display:flex;align-items:center;justify-content:center;min-height:120px;background:#eee;color:#666;border-radius:4px;font-size:.9rem}
.stack{position:relative}.stack img.over{position:absolute;left:0;top:0}
.viewer input[type=range]{width:100%;margin:4px 0 0}
.viewer button{font:inherit;font-size:.8rem;padding:0 8px}.viewer figcaption{white-space:nowrap}
.metrics{font-size:.9rem;margin-top:6px}
.hide-pass .pair.v-pass{display:none}
.notcompared li{word-break:break-all}
)CSS";

// The viewer: the new image drawn over the reference, clipped from the left
// at the slider's value (0: all new, 100: all reference); "flip" jumps
// between the two ends. data-showing says which is in view.
const char* kScript = R"JS(
(function () {
  function show(viewer, value) {
    var over = viewer.querySelector('img.over'), slide = viewer.querySelector('input.slide');
    slide.value = value;
    over.style.clipPath = 'inset(0 0 0 ' + value + '%)';
    viewer.dataset.showing = value >= 100 ? 'reference' : value <= 0 ? 'new' : 'both';
    viewer.querySelector('.showing').textContent =
      value >= 100 ? 'reference' : value <= 0 ? 'new' : 'reference | new';
  }
  document.querySelectorAll('.viewer').forEach(function (viewer) {
    var slide = viewer.querySelector('input.slide');
    slide.addEventListener('input', function () { show(viewer, Number(slide.value)); });
    viewer.querySelector('button.flip').addEventListener('click', function () {
      show(viewer, viewer.dataset.showing === 'reference' ? 0 : 100);
    });
    show(viewer, Number(slide.value));
  });
  var hide = document.getElementById('hide-pass');
  if (hide) hide.addEventListener('change', function () {
    document.body.classList.toggle('hide-pass', hide.checked);
  });
})();
)JS";

std::string metricsTable(const PairResult& r, const Thresholds& t) {
  const Metrics& m = *r.metrics;
  std::ostringstream out;
  out << "<table class=\"metrics\"><tr><th>size</th><td>" << m.width << "×" << m.height << ", " << m.channels
      << (m.channels == 1 ? " channel" : " channels") << "</td><th>mean</th><td>" << number(m.mean)
      << "</td><th>RMS</th><td>" << number(m.rms) << "</td><th>PSNR</th><td>"
      << (std::isinf(m.psnr) && m.psnr > 0 ? std::string("∞ (identical)") : number(m.psnr) + " dB")
      << "</td></tr><tr><th>max</th><td>" << number(m.max);
  if (m.max != 0.0) out << " at (" << m.max_x << ", " << m.max_y << ", " << escape(m.max_channel) << ")";
  out << "</td><th>over --warn " << number(t.warn) << "</th><td>" << m.over_warn << " ("
      << number(m.percentOverWarn()) << "%)</td><th>over --fail " << number(t.fail) << "</th><td>"
      << m.over_fail << " (" << number(m.percentOverFail()) << "%)</td><th>pixels</th><td>" << m.pixels
      << "</td></tr></table>";
  return out.str();
}

/// Removes the report folders' temporaries beside `dir` that runs killed
/// while writing left (this host's, of processes that are gone); a live
/// run's are kept.
void removeStaleReportTemporaries(const fs::path& dir) {
  std::error_code error;
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  fs::directory_iterator it(parent, error);
  if (error) return;
  for (const fs::directory_entry& entry : it) {
    TemporaryOwner owner;
    if (!parseTemporaryName(entry.path().filename().string(), owner)) continue;
    if (owner.target != dir.filename().string() || owner.host != hostName()) continue;
    if (!entry.is_directory(error) || owner.pid <= 0) continue;
    if (::kill(static_cast<pid_t>(owner.pid), 0) == 0 || errno != ESRCH) continue;
    fs::remove_all(entry.path(), error);
  }
}

}  // namespace

std::string reportImageName(const std::string& name) { return endsWithPng(name) ? name : name + ".png"; }

std::vector<const PairResult*> worstFirst(const std::vector<PairResult>& results) {
  std::vector<const PairResult*> rows;
  for (const PairResult& r : results) rows.push_back(&r);
  auto key = [](const PairResult* r) {
    const Metrics m = r->metrics.value_or(Metrics{});
    // NaN sorts as the largest.
    const double max = std::isnan(m.max) ? std::numeric_limits<double>::infinity() : m.max;
    const double mean = std::isnan(m.mean) ? std::numeric_limits<double>::infinity() : m.mean;
    return std::make_tuple(severityRank(r->verdict), -static_cast<double>(m.over_fail), -max, -mean);
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const PairResult* x, const PairResult* y) { return key(x) < key(y); });
  return rows;
}

std::string reportHtml(const std::string& a, const std::string& b, InputKind kind, const Thresholds& t,
                       const std::vector<PairResult>& results) {
  const nlohmann::json data = reportJson(a, b, kind, t, results);
  const Verdict overall = overallVerdict(results);
  std::ostringstream out;
  out << "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>" << upper(nameOf(kVerdictNames, overall)) << ": compare " << escape(a) << " and "
      << escape(b) << "</title>\n<link rel=\"icon\" href=\"data:,\">\n<style>" << kStyle
      << "</style>\n</head>\n<body>\n";
  out << "<h1>" << upper(nameOf(kVerdictNames, overall)) << " (exit " << exitCodeOf(overall)
      << "): " << results.size() << (results.size() == 1 ? " pair" : " pairs") << "</h1>\n";
  out << "<div class=\"summary\">\n<div><table><tr><th>reference (A)</th><td><code>" << escape(a)
      << "</code></td></tr><tr><th>new (B)</th><td><code>" << escape(b) << "</code></td></tr></table>\n"
      << "<p class=\"counts\">";
  for (const auto& entry : kVerdictNames) {
    std::size_t count = 0;
    for (const PairResult& r : results) count += r.verdict == entry.value ? 1 : 0;
    out << "<span class=\"" << entry.name << (count == 0 ? " zero" : "") << "\" data-count=\"" << count
        << "\">" << count << " " << entry.name << "</span>";
  }
  out << "</p>\n<label><input type=\"checkbox\" id=\"hide-pass\"> hide passing frames</label></div>\n";
  out << "<div><table class=\"thresholds\"><tr><th colspan=\"2\">thresholds</th></tr>"
      << "<tr><th>--fail</th><td>" << number(t.fail) << "</td></tr><tr><th>--failpercent</th><td>"
      << number(t.fail_percent) << " %</td></tr><tr><th>--warn</th><td>" << number(t.warn)
      << "</td></tr><tr><th>--warnpercent</th><td>" << number(t.warn_percent)
      << " %</td></tr><tr><th>--hardfail</th><td>" << number(t.hard_fail) << "</td></tr></table></div>\n";
  out << "<div class=\"rule\"><p>A pair fails when more than --failpercent % of its pixels have a channel<br>"
      << "differing by more than --fail, or any by more than --hardfail; it warns<br>"
      << "likewise on --warn. Differences are absolute per channel (PNG 0..1).<br>"
      << "Heat map: black → red → yellow → white, white the largest difference.</p></div>\n";
  const std::vector<const PairResult*> rows = worstFirst(results);
  std::vector<std::pair<std::size_t, const PairResult*>> not_compared;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!rows[i]->metrics) not_compared.emplace_back(i, rows[i]);
  if (!not_compared.empty()) {
    out << "<div class=\"notcompared\"><b>not compared (" << not_compared.size() << ")</b><ul>";
    for (const auto& [i, r] : not_compared)
      out << "<li><a href=\"#pair-" << i << "\">" << nameOf(kVerdictNames, r->verdict) << ": "
          << escape(r->pair.name) << "</a></li>";
    out << "</ul></div>\n";
  }
  out << "</div>\n<main>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const PairResult& r = *rows[i];
    const char* verdict = nameOf(kVerdictNames, r.verdict);
    const std::string file = reportImageName(r.pair.name);
    const Metrics m = r.metrics.value_or(Metrics{});
    out << "<section class=\"pair v-" << verdict << "\" id=\"pair-" << i << "\" data-verdict=\"" << verdict
        << "\" data-rank=\"" << severityRank(r.verdict) << "\" data-over-fail=\"" << m.over_fail
        << "\" data-max=\"" << number(m.max) << "\" data-mean=\"" << number(m.mean)
        << "\">\n<h2><span class=\"badge\">" << upper(verdict) << "</span><a href=\"#pair-" << i << "\">"
        << escape(r.pair.name) << "</a></h2>\n";
    if (!r.reason.empty()) out << "<p class=\"reason\">" << escape(r.reason) << "</p>\n";
    const bool show_a = showsA(r), show_b = showsB(r);
    const char* absent = r.verdict == Verdict::kMissing ? "no such file" : "not readable";
    out << "<div class=\"panels\">" << figure("reference", url("ref", file), r, show_a, absent)
        << figure("new", url("new", file), r, show_b, absent);
    if (r.metrics) {
      out << figure("difference", url("diff", file), r, true, "")
          << "<figure class=\"viewer\" data-showing=\"both\"><figcaption><button type=\"button\" "
             "class=\"flip\" "
             "title=\"flip between reference and new\">flip</button><span class=\"showing\">reference | new"
             "</span></figcaption>"
             "<div class=\"stack\">"
          << image(url("ref", file), "reference " + r.pair.name, r, "under")
          << image(url("new", file), "new " + r.pair.name, r, "over")
          << "</div><input type=\"range\" class=\"slide\" min=\"0\" max=\"100\" value=\"50\" "
             "aria-label=\"slide between reference and new\"></figure>";
    }
    out << "</div>\n";
    if (r.metrics) out << metricsTable(r, t) << "\n";
    out << "</section>\n";
  }
  // The data, inlined: every '<' escaped, so nothing in it can end the script.
  std::string json = formatJson(data);
  std::string safe;
  for (const char c : json) safe += c == '<' ? std::string("\\u003c") : std::string(1, c);
  out << "</main>\n<p><small>liondance " << kVersion << " compare --report</small></p>\n"
      << "<script type=\"application/json\" id=\"compare-data\">" << safe << "</script>\n"
      << "<script>" << kScript << "</script>\n</body>\n</html>\n";
  return out.str();
}

HtmlReport::HtmlReport(std::string dir) : dir_(std::move(dir)) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  std::error_code error;
  if (fs::exists(dir_, error)) {
    if (!fs::is_directory(dir_, error))
      throw std::runtime_error("cannot write the report " + dir_ + ": a file is in the way");
    if (!fs::is_empty(dir_, error) && !fs::exists(fs::path(dir_) / "index.html", error))
      throw std::runtime_error("cannot write the report " + dir_ +
                               ": the folder holds other files (it replaces only an earlier report)");
  }
  const fs::path parent = fs::path(dir_).parent_path();
  if (!parent.empty()) {
    fs::create_directories(parent, error);
    if (error) throw std::runtime_error("cannot create " + parent.string() + ": " + error.message());
  }
  removeStaleReportTemporaries(dir_);
  temporary_ = temporaryPathFor(dir_);
  for (const char* sub : {"", "ref", "new", "diff"}) {
    fs::create_directories(fs::path(temporary_) / sub, error);
    if (error)
      throw std::runtime_error("cannot create the report folder " + temporary_ + ": " + error.message());
  }
}

HtmlReport::~HtmlReport() {
  if (committed_) return;
  std::error_code error;
  fs::remove_all(temporary_, error);
}

std::string HtmlReport::diffPathFor(const FramePair& pair) const {
  return (fs::path(temporary_) / "diff" / reportImageName(pair.name)).string();
}

void HtmlReport::commit(const std::string& a, const std::string& b, InputKind kind,
                        const Thresholds& thresholds, const std::vector<PairResult>& results) {
  for (const PairResult& r : results) {
    const std::string file = reportImageName(r.pair.name);
    for (const auto& [shown, source, folder] :
         {std::tuple{showsA(r), &r.pair.a, "ref"}, std::tuple{showsB(r), &r.pair.b, "new"}}) {
      if (!shown) continue;
      const std::string target = (fs::path(temporary_) / folder / file).string();
      if (endsWithPng(*source)) {
        std::error_code error;
        fs::copy_file(*source, target, fs::copy_options::overwrite_existing, error);
        if (error)
          throw std::runtime_error("cannot copy " + *source + " to " + target + ": " + error.message());
      } else {
        writePreviewPng(*source, target);
      }
    }
  }
  writeFileAtomically((fs::path(temporary_) / "index.html").string(),
                      reportHtml(a, b, kind, thresholds, results));
  // Swap the finished folder in: atomically over an earlier report (Linux's
  // RENAME_EXCHANGE), then remove the old one now under the temporary name.
  std::error_code error;
  if (fs::exists(dir_, error)) {
    if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
      // A file system without RENAME_EXCHANGE: out of the way, then in.
      fs::remove_all(dir_, error);
      if (error) throw std::runtime_error("cannot replace the report " + dir_ + ": " + error.message());
      fs::rename(temporary_, dir_, error);
      if (error)
        throw std::runtime_error("cannot rename " + temporary_ + " to " + dir_ + ": " + error.message());
      committed_ = true;
      return;
    }
    committed_ = true;
    fs::remove_all(temporary_, error);
    return;
  }
  fs::rename(temporary_, dir_, error);
  if (error) throw std::runtime_error("cannot rename " + temporary_ + " to " + dir_ + ": " + error.message());
  committed_ = true;
}

}  // namespace liondance::cli
