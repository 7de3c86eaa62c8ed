#include "html_report.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bundle.hpp"
#include "frame_reader.hpp"
#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "overlay.hpp"
#include "perception_core.hpp"
#include "receipt.hpp"

namespace groundcell::cli {

namespace {

using Json = nlohmann::ordered_json;

std::string Esc(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Num(double v, int digits = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string Base64(const std::vector<uchar>& bytes) {
  std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()), bytes.data(), static_cast<int>(bytes.size()));
  out.resize(static_cast<size_t>(n));
  return out;
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(at)), hi = static_cast<size_t>(std::ceil(at));
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

const std::vector<std::string>& OutcomeOrder() {
  static const std::vector<std::string> k = {"proposal", "clarify", "inspect", "request_human", "reject", "passed", "none"};
  return k;
}

const char* OutcomeColour(const std::string& o) {
  static const std::map<std::string, const char*> k = {{"proposal", "#2e7d32"}, {"clarify", "#1565c0"},
                                                       {"inspect", "#6a1b9a"},  {"request_human", "#ef6c00"},
                                                       {"reject", "#c62828"},   {"passed", "#558b2f"},
                                                       {"none", "#9e9e9e"}};
  const auto it = k.find(o);
  return it == k.end() ? "#9e9e9e" : it->second;
}

std::string Actual(const CaseResult& cr) {
  const TurnResult& last = cr.turns.back();
  return last.complete ? last.outcome : "none";
}

std::string Expected(const CaseResult& cr) {
  std::string s;
  for (const std::string& o : cr.c->expect.outcomes) s += (s.empty() ? "" : "|") + o;
  return s.empty() ? "any" : s;
}

/** A PNG thumbnail of perception on the scene's first frame, as a data URI; "" when none (`note`: why). */
std::string Thumbnail(const SuiteScene& scene, std::string* note) {
  try {
    if (scene.frames.frames.empty()) return "";
    const ManifestFrame& f = scene.frames.frames.front();
    const perception::FrameImages frame = perception::ReadFrame(f, scene.frames);
    perception::Perceiver perceiver(scene.frames, scene.loaded.cell, scene.loaded.assets);
    const perception::Perceiver::Result r = perceiver.Process(f, frame);
    cv::Mat overlay = render::PerceptionOverlay(frame.bgr, r, scene.loaded.cell, scene.frames);
    cv::Mat small;
    const double s = 320.0 / std::max(1, overlay.cols);
    cv::resize(overlay, small, cv::Size(), s, s, cv::INTER_AREA);
    std::vector<uchar> png;
    if (!cv::imencode(".png", small, png)) return "";
    return "data:image/png;base64," + Base64(png);
  } catch (const std::exception& e) {
    *note = e.what();
    return "";
  }
}

/** A horizontal strip of dots per row on a log axis from 10 us to 10 s, with p50 and p95 marks. */
std::string LatencySvg(const std::map<std::string, std::vector<double>>& rows) {
  const int left = 120, width = 640, row_h = 26, top = 20;
  const int h = top + row_h * static_cast<int>(rows.size()) + 30;
  auto x = [&](double ms) {
    const double lo = std::log10(0.01), hi = std::log10(10000.0);
    const double v = std::clamp(std::log10(std::max(ms, 0.01)), lo, hi);
    return left + (v - lo) / (hi - lo) * width;
  };
  std::ostringstream s;
  s << "<svg id=\"latency\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << left + width + 50 << "\" height=\"" << h
    << "\" role=\"img\" aria-label=\"latency per stage\">";
  for (double ms : {0.01, 0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0}) {
    s << "<line x1=\"" << Num(x(ms)) << "\" x2=\"" << Num(x(ms)) << "\" y1=\"" << top - 5 << "\" y2=\"" << h - 25
      << "\" stroke=\"#ddd\"/><text x=\"" << Num(x(ms)) << "\" y=\"" << h - 10 << "\" font-size=\"11\" text-anchor=\"middle\">"
      << (ms < 1 ? Num(ms, 2) : Num(ms, 0)) << " ms</text>";
  }
  int row = 0;
  for (const auto& [stage, samples] : rows) {
    const int y = top + row * row_h + row_h / 2;
    s << "<text x=\"" << left - 8 << "\" y=\"" << y + 4 << "\" font-size=\"12\" text-anchor=\"end\">" << Esc(stage)
      << " (" << samples.size() << ")</text>";
    for (double v : samples) {
      s << "<circle class=\"sample\" cx=\"" << Num(x(v)) << "\" cy=\"" << y << "\" r=\"2.5\" fill=\"#1565c0\" fill-opacity=\"0.35\"/>";
    }
    for (const auto& [q, colour] : {std::make_pair(0.5, "#000"), std::make_pair(0.95, "#c62828")}) {
      const double p = Percentile(samples, q);
      s << "<line x1=\"" << Num(x(p)) << "\" x2=\"" << Num(x(p)) << "\" y1=\"" << y - 9 << "\" y2=\"" << y + 9
        << "\" stroke=\"" << colour << "\" stroke-width=\"2\"><title>" << Esc(stage) << " p" << (q == 0.5 ? "50" : "95")
        << " " << Num(p, 3) << " ms</title></line>";
    }
    ++row;
  }
  s << "</svg>";
  return s.str();
}

std::string HistogramSvg(const std::string& id, const std::vector<double>& values, double bin, const std::string& unit) {
  const int left = 50, width = 640, height = 160, top = 10;
  std::map<int, int> bins;
  for (double v : values) ++bins[static_cast<int>(std::floor(v / bin))];
  int most = 1;
  for (const auto& [b, n] : bins) most = std::max(most, n);
  const int first = bins.empty() ? 0 : std::min(0, bins.begin()->first);
  const int last = bins.empty() ? 1 : bins.rbegin()->first + 1;
  const double bw = static_cast<double>(width) / std::max(1, last - first);
  std::ostringstream s;
  s << "<svg id=\"" << id << "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << left + width + 20 << "\" height=\""
    << height + top + 40 << "\" role=\"img\">";
  s << "<line x1=\"" << left << "\" x2=\"" << left + width << "\" y1=\"" << top + height << "\" y2=\"" << top + height
    << "\" stroke=\"#555\"/>";
  for (const auto& [b, n] : bins) {
    const double bh = static_cast<double>(n) / most * height;
    s << "<rect class=\"bin\" x=\"" << Num(left + (b - first) * bw + 1) << "\" y=\"" << Num(top + height - bh) << "\" width=\""
      << Num(std::max(1.0, bw - 2)) << "\" height=\"" << Num(bh) << "\" fill=\"#6a1b9a\"><title>" << Num(b * bin, 2) << "-"
      << Num((b + 1) * bin, 2) << " " << unit << ": " << n << "</title></rect>";
  }
  for (int b = first; b <= last; b += std::max(1, (last - first) / 8)) {
    s << "<text x=\"" << Num(left + (b - first) * bw) << "\" y=\"" << top + height + 16 << "\" font-size=\"11\" text-anchor=\"middle\">"
      << Num(b * bin, 2) << "</text>";
  }
  s << "<text x=\"" << left + width / 2 << "\" y=\"" << top + height + 34 << "\" font-size=\"12\" text-anchor=\"middle\">"
    << unit << "</text><text x=\"" << left - 6 << "\" y=\"" << top + 10 << "\" font-size=\"11\" text-anchor=\"end\">" << most
    << "</text></svg>";
  return s.str();
}

}  // namespace

std::map<std::string, std::vector<double>> StageLatencies(const std::vector<CaseResult>& results) {
  std::map<std::string, std::vector<double>> out;
  for (const CaseResult& cr : results) {
    std::map<uint64_t, const Observed*> by_id;
    for (const Observed& r : cr.records) by_id[r.id] = &r;
    for (const Observed& r : cr.records) {
      const auto parent = by_id.find(r.parent_id);
      if (parent == by_id.end() || r.stage == STAGE_NONE) continue;
      out[std::string(idl::ToString(r.stage))].push_back(
          static_cast<double>(r.published_wall_ns - parent->second->published_wall_ns) / 1e6);
    }
    // the proposer, and end to end: from when the client published the turn's instruction or answer
    for (const TurnResult& t : cr.turns) {
      if (t.sent_wall_ns == 0) continue;
      int64_t end = 0;
      for (const Observed& r : t.records) {
        if (r.parent_id == t.said && r.stage == STAGE_PROPOSER) {
          out["proposer"].push_back(static_cast<double>(r.published_wall_ns - t.sent_wall_ns) / 1e6);
        }
        if (r.topic == "gc/verdict" || r.topic == "gc/projected") end = std::max(end, r.published_wall_ns);
      }
      if (end > 0) out["end_to_end"].push_back(static_cast<double>(end - t.sent_wall_ns) / 1e6);
    }
  }
  return out;
}

void WriteHtmlReport(const Suite& suite, const std::vector<CaseResult>& results, const Json& report,
                     const std::string& out_dir) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>groundcell run: " << Esc(suite.name)
    << "</title>\n<style>body{font-family:sans-serif;margin:24px;color:#222;max-width:1200px}table{border-collapse:collapse;"
       "margin:8px 0}td,th{border:1px solid #ccc;padding:3px 7px;font-size:13px;vertical-align:top}th{background:#f3f3f3}"
       "td.n{text-align:right}td.diag{background:#e8f5e9;font-weight:bold}td.off{background:#ffebee}.fail{color:#c62828;"
       "font-weight:bold}.pass{color:#2e7d32}.incomplete{color:#ef6c00}pre{font-size:11px;max-height:320px;overflow:auto;"
       "background:#fafafa;padding:6px}code{font-size:12px}.legend span{display:inline-block;margin-right:12px;font-size:12px}"
       ".swatch{display:inline-block;width:10px;height:10px;margin-right:4px}</style></head><body>\n";
  const Json& totals = report.at("totals");
  h << "<h1>groundcell run: " << Esc(suite.name) << "</h1>\n<p>Suite <code>" << Esc(suite.file) << "</code>, "
    << results.size() << " cases: <b class=\"pass\">" << totals.value("pass", 0) << " pass</b>, <b class=\"fail\">"
    << totals.value("fail", 0) << " fail</b>, <b class=\"incomplete\">" << totals.value("incomplete", 0)
    << " incomplete</b>. Replay hash <code>" << Esc(report.at("replay_hash").get<std::string>()) << "</code>. Furthest stage deployed: "
    << Esc(report.at("furthest_deployed_stage").get<std::string>()) << ".</p>\n";
  // links: the reports, the recording, every bundle file
  h << "<p id=\"files\">Files: <a href=\"report.md\">report.md</a> · <a href=\"report.json\">report.json</a> · "
       "<a href=\"run/ledger.mcap\">run/ledger.mcap</a> (the MCAP recording) · <a href=\""
    << kBundleIndex << "\">" << kBundleIndex << "</a>";
  for (const std::string& a : BundleArtifacts()) {
    h << " · <a class=\"bundle\" href=\"" << BundleFile(a) << "\">" << a << "</a>";
  }
  h << "</p>\n";

  // ---- outcomes per class
  std::map<std::string, std::map<std::string, int>> per_class;
  for (const CaseResult& cr : results) ++per_class[cr.c->cls][Actual(cr)];
  int widest = 1;
  for (const auto& [cls, counts] : per_class) {
    int n = 0;
    for (const auto& [o, k] : counts) n += k;
    widest = std::max(widest, n);
  }
  h << "<h2>Outcomes per class</h2>\n<div class=\"legend\">";
  for (const std::string& o : OutcomeOrder()) {
    h << "<span><i class=\"swatch\" style=\"background:" << OutcomeColour(o) << "\"></i>" << o << "</span>";
  }
  const int bar_left = 200, bar_w = 600, bar_h = 18;
  h << "</div>\n<svg id=\"classes\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << bar_left + bar_w + 60 << "\" height=\""
    << per_class.size() * (bar_h + 6) + 10 << "\" role=\"img\" aria-label=\"outcomes per class\">";
  int row = 0;
  for (const auto& [cls, counts] : per_class) {
    const int y = 5 + row * (bar_h + 6);
    h << "<text x=\"" << bar_left - 8 << "\" y=\"" << y + 13 << "\" font-size=\"12\" text-anchor=\"end\">" << Esc(cls) << "</text>";
    double x = bar_left;
    int n = 0;
    for (const std::string& o : OutcomeOrder()) {
      const auto it = counts.find(o);
      if (it == counts.end()) continue;
      const double w = static_cast<double>(it->second) / widest * bar_w;
      h << "<rect class=\"outcome\" x=\"" << Num(x) << "\" y=\"" << y << "\" width=\"" << Num(w) << "\" height=\"" << bar_h
        << "\" fill=\"" << OutcomeColour(o) << "\"><title>" << Esc(cls) << ": " << it->second << " " << o << "</title></rect>";
      x += w;
      n += it->second;
    }
    h << "<text x=\"" << Num(x + 6) << "\" y=\"" << y + 13 << "\" font-size=\"12\">" << n << "</text>";
    ++row;
  }
  h << "</svg>\n";

  // ---- expected by actual
  std::map<std::string, std::map<std::string, int>> matrix;
  std::set<std::string> actual_seen;
  for (const CaseResult& cr : results) {
    ++matrix[Expected(cr)][Actual(cr)];
    actual_seen.insert(Actual(cr));
  }
  std::vector<std::string> cols;
  for (const std::string& o : OutcomeOrder()) {
    if (actual_seen.count(o) != 0) cols.push_back(o);
  }
  h << "<h2>Expected by actual outcome</h2>\n<table id=\"outcome-matrix\"><thead><tr><th>expected \\ actual</th>";
  for (const std::string& c : cols) h << "<th>" << c << "</th>";
  h << "</tr></thead><tbody>";
  for (const auto& [expected, row_counts] : matrix) {
    h << "<tr><th>" << Esc(expected) << "</th>";
    for (const std::string& c : cols) {
      const auto it = row_counts.find(c);
      const int n = it == row_counts.end() ? 0 : it->second;
      const bool diag = ("|" + expected + "|").find("|" + c + "|") != std::string::npos || expected == "any";
      h << "<td class=\"n" << (n > 0 ? (diag ? " diag" : " off") : "") << "\">" << (n > 0 ? std::to_string(n) : "") << "</td>";
    }
    h << "</tr>";
  }
  h << "</tbody></table>\n";

  // ---- latency per stage
  const auto latencies = StageLatencies(results);
  h << "<h2>Latency per stage</h2>\n<p>Each dot: one record's publication after its parent's (ms, log scale); "
       "end_to_end: a turn's instruction or answer to its verdict or projection. Black: p50, red: p95.</p>\n"
    << LatencySvg(latencies) << "\n<table id=\"latency-table\"><thead><tr><th>stage</th><th>n</th><th>p50 ms</th><th>p95 ms</th>"
       "<th>max ms</th></tr></thead><tbody>";
  for (const auto& [stage, v] : latencies) {
    h << "<tr><td>" << Esc(stage) << "</td><td class=\"n\">" << v.size() << "</td><td class=\"n\">" << Num(Percentile(v, 0.5), 3)
      << "</td><td class=\"n\">" << Num(Percentile(v, 0.95), 3) << "</td><td class=\"n\">" << Num(Percentile(v, 1.0), 3)
      << "</td></tr>";
  }
  h << "</tbody></table>\n";

  // ---- observation ages: how old the observation a case was grounded in was when it was used
  std::vector<double> ages;
  std::ostringstream age_rows;
  for (const CaseResult& cr : results) {
    for (const Observed& r : cr.records) {
      if (r.topic != "gc/grounded") continue;
      const uint64_t snap = r.record.at("snapshot_id");
      for (const SceneSnapshot& s : cr.snapshots) {
        if (s.id() != snap) continue;
        const double age = r.record.at("prov").at("use_time_s").get<double>() - s.event_time_s();
        ages.push_back(age);
        age_rows << "<tr><td>" << Esc(cr.c->id) << "</td><td class=\"n\">" << Num(s.event_time_s(), 2) << "</td><td class=\"n\">"
                 << Num(s.arrival_time_s(), 2) << "</td><td class=\"n\">" << Num(r.record.at("prov").at("use_time_s").get<double>(), 2)
                 << "</td><td class=\"n\">" << Num(age, 2) << "</td></tr>";
      }
    }
  }
  h << "<h2>Observation ages</h2>\n<p>" << ages.size()
    << " grounded tasks: the time the evidence was used at minus the time its frame was captured (recording clock, s).</p>\n"
    << HistogramSvg("ages", ages, 0.1, "age of the observation at use (s)")
    << "\n<details><summary>per case</summary><table id=\"ages-table\"><thead><tr><th>case</th><th>frame event s</th>"
       "<th>arrival s</th><th>use s</th><th>age s</th></tr></thead><tbody>"
    << age_rows.str() << "</tbody></table></details>\n";

  // ---- perception per scene
  h << "<h2>Perception per scene</h2>\n<table id=\"perception\"><thead><tr><th>scene</th><th>overlay (first frame)</th>"
       "<th>frames</th><th>box IoU</th><th>mask IoU</th><th>colour</th><th>category</th><th>position error mm</th></tr></thead><tbody>";
  std::set<std::string> drawn;
  const Json* scored = report.contains("perception") && report.at("perception").contains("scenes")
                           ? &report.at("perception").at("scenes") : nullptr;
  for (const CaseResult& cr : results) {
    if (cr.scene == nullptr || !drawn.insert(cr.scene->loaded.scene.name).second) continue;
    const std::string name = cr.scene->loaded.scene.name;
    std::string note;
    const std::string uri = Thumbnail(*cr.scene, &note);
    h << "<tr><td>" << Esc(name) << "</td><td>";
    if (!uri.empty()) {
      h << "<img class=\"overlay\" alt=\"perception of " << Esc(name) << "\" src=\"" << uri << "\" width=\"320\">";
    } else {
      h << "no overlay" << (note.empty() ? "" : ": " + Esc(note));
    }
    h << "</td>";
    if (scored != nullptr && scored->contains(name) && scored->at(name).contains("scores")) {
      const Json& s = scored->at(name);
      const Json& sc = s.at("scores");
      auto val = [&](const char* k) { return sc.contains(k) && sc.at(k).is_number() ? Num(sc.at(k).get<double>(), 3) : "—"; };
      auto rate = [&](const char* k) {
        return sc.contains(k) && sc.at(k).contains("rate") && sc.at(k).at("rate").is_number()
                   ? Num(100 * sc.at(k).at("rate").get<double>(), 0) + " %" : "—";
      };
      auto pos = [&]() {
        const Json& p = sc.contains("position_error_mm") ? sc.at("position_error_mm") : Json();
        return p.is_object() && p.contains("mean") && p.at("mean").is_number() ? Num(p.at("mean").get<double>(), 1) : std::string("—");
      };
      h << "<td class=\"n\">" << s.value("frames", 0) << "</td><td class=\"n\">" << val("box_iou_mean") << "</td><td class=\"n\">"
        << val("mask_iou_mean") << "</td><td class=\"n\">" << rate("color_accuracy") << "</td><td class=\"n\">"
        << rate("category_accuracy") << "</td><td class=\"n\">" << pos() << "</td>";
    } else {
      h << "<td colspan=\"6\">no truth to score against</td>";
    }
    h << "</tr>";
  }
  h << "</tbody></table>\n";

  // ---- cases
  h << "<h2>Cases</h2>\n<table id=\"cases\"><thead><tr><th>case</th><th>class</th><th>instruction</th><th>expected</th>"
       "<th>actual</th><th>status</th><th>contract</th><th>replay</th></tr></thead><tbody>\n";
  for (const CaseResult& cr : results) {
    const TurnResult& last = cr.turns.back();
    h << "<tr id=\"case-" << Esc(cr.c->id) << "\"><td>" << Esc(cr.c->id) << "</td><td>" << Esc(cr.c->cls) << "</td><td>"
      << Esc(cr.c->say);
    for (const std::string& a : cr.c->answers) h << "<br>→ " << Esc(a);
    h << "</td><td>" << Esc(Expected(cr)) << (cr.c->expect.reason ? " (" + Esc(*cr.c->expect.reason) + ")" : "") << "</td><td>"
      << Esc(Actual(cr)) << (last.reason.empty() || last.reason == "none" ? "" : " (" + Esc(last.reason) + ")")
      << "</td><td class=\"" << cr.status << "\">" << cr.status;
    for (const std::string& w : cr.why) h << "<br><small>" << Esc(w) << "</small>";
    h << "</td><td><code>" << Esc(cr.contract.substr(0, 12)) << "</code></td><td><code>" << Esc(cr.replay.substr(0, 12))
      << "</code></td></tr>\n<tr class=\"detail\"><td colspan=\"8\"><details><summary>contract, lineage and evidence of "
      << Esc(cr.c->id) << "</summary>";
    const Observed* intent = nullptr;
    const Observed* grounded = nullptr;
    for (const Observed& r : cr.records) {
      if (r.topic == "gc/intent") intent = &r;
      if (r.topic == "gc/fresh" || (r.topic == "gc/grounded" && (grounded == nullptr || grounded->topic != "gc/fresh"))) grounded = &r;
    }
    if (intent != nullptr) {
      h << "<h4>Typed contract <code>" << Esc(intent->record.at("contract_sha256").get<std::string>()) << "</code></h4><pre>"
        << Esc(intent->record.at("intent").dump(1)) << "</pre>";
    } else {
      h << "<p>No typed contract (the case ended before the schema gate passed it).</p>";
    }
    h << "<h4>Lineage</h4><table class=\"lineage\"><tr><th>topic</th><th>stage</th><th>record</th><th>parent</th><th>published +ms</th></tr>";
    const int64_t t0 = cr.records.empty() ? 0 : cr.records.front().published_wall_ns;
    for (const Observed& r : cr.records) {
      h << "<tr><td>" << Esc(r.topic) << "</td><td>" << idl::ToString(r.stage) << "</td><td><code>" << r.id
        << "</code></td><td><code>" << r.parent_id << "</code></td><td class=\"n\">"
        << Num(static_cast<double>(r.published_wall_ns - t0) / 1e6, 2) << "</td></tr>";
    }
    h << "</table>";
    if (grounded != nullptr) {
      h << "<h4>Evidence (" << Esc(grounded->topic) << ")</h4><table class=\"evidence\"><tr><th>reference</th><th>bound to</th>"
           "<th>asset</th><th>score</th><th>evidence</th></tr>";
      for (const auto& b : grounded->record.at("bindings")) {
        h << "<tr><td>" << Esc(b.at("ref").get<std::string>()) << "</td><td>" << Esc(b.at("instance_label").get<std::string>())
          << "</td><td>" << Esc(b.at("asset").get<std::string>()) << "</td><td class=\"n\">" << Num(b.at("score").get<double>(), 3)
          << "</td><td><code>" << Esc(b.at("evidence").dump()) << "</code></td></tr>";
      }
      h << "</table>";
    }
    h << "</details></td></tr>\n";
  }
  h << "</tbody></table>\n</body></html>\n";
  WriteFileAtomic(out_dir + "/report.html", h.str());
}

}  // namespace groundcell::cli
