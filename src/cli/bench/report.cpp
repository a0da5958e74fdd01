#include "cli/bench/report.h"

#include <cstdio>
#include <iomanip>
#include <sstream>

namespace rastray::bench {

std::string time_text(double s) {
  char buf[32];
  if (s >= 1)
    std::snprintf(buf, sizeof buf, "%.2f s", s);
  else if (s >= 1e-3)
    std::snprintf(buf, sizeof buf, "%.1f ms", s * 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.0f us", s * 1e6);
  return buf;
}

namespace {

std::string stats_text(const Stats& s) {
  return time_text(s.median) + " [" + time_text(s.min) + " - " + time_text(s.max) + "]";
}

std::string factor_text(std::optional<double> f) {
  if (!f) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2fx", *f);
  return buf;
}

const Row* find(const SceneBench& b, const std::string& loop) {
  for (const Row& r : b.rows)
    if (r.loop == loop) return &r;
  return nullptr;
}

nlohmann::json stats_json(const std::string& name, const Stats& s) {
  return {{"name", name}, {"median_s", s.median}, {"min_s", s.min}, {"max_s", s.max}, {"runs", s.runs}};
}

}  // namespace

std::vector<Target> targets(const SceneBench& b) {
  std::vector<Target> t;
  auto ratio = [&](const char* loop, const char* what, double limit, double milestone) {
    const Row* r = find(b, loop);
    if (r && r->ratio()) t.push_back({what, *r->ratio(), limit, true, milestone});
  };
  ratio("primary", "primary rays, ours / embree", 1.0, 2.0);
  ratio("primary-packets", "primary rays, packets of 8, ours / embree", 1.0, 0);
  ratio("build", "BVH build, ours / embree commit", 1.0, 1.5);  // milestone: the earlier target
  ratio("raster", "raster frame, ours / gl", 0.5, 1.0);  // milestone: the earlier target
  ratio("raster-primary", "raster primary pass / raytrace primary", 0.5, 0);
  const Row *raster = find(b, "raster"), *raytrace = find(b, "raytrace");
  if (raster && raytrace && raytrace->ours_time.median > 0)
    t.push_back({"raster frame / raytrace frame", raster->ours_time.median / raytrace->ours_time.median, 1.0, true, 0});
  for (const char* loop : {"raster", "raytrace"}) {
    const Row* r = find(b, loop);
    if (r && r->speedup())
      t.push_back({std::string(loop) + " frame, 1 thread / " + std::to_string(b.threads) + " threads", *r->speedup(),
                   1.8, false, 0});
  }
  return t;
}

void print_table(std::ostream& out, const SceneBench& b) {
  out << b.scene << ": " << b.triangles << " triangles"
      << (b.spheres ? ", " + std::to_string(b.spheres) + " spheres" : "") << ", " << b.width << "x" << b.height << ", "
      << b.threads << " thread" << (b.threads > 1 ? "s" : "") << " (median [min - max] of "
      << (b.rows.empty() ? 0 : b.rows.front().ours_time.runs) << " runs)\n";
  out << std::left << std::setw(34) << "loop" << std::setw(32) << "ours" << std::setw(24) << "peer" << std::setw(32)
      << "peer time" << std::setw(10) << "ours/peer" << std::setw(12) << "ours 1 thr" << std::setw(9) << "speed-up"
      << "peer 1 thr\n";
  for (const Row& r : b.rows) {
    out << std::setw(34) << r.label << std::setw(32) << stats_text(r.ours_time) << std::setw(24)
        << (r.peer.empty() ? "-" : r.peer.substr(0, 23)) << std::setw(32)
        << (r.peer_time ? stats_text(*r.peer_time) : (r.peer.empty() ? "-" : "unavailable")) << std::setw(10)
        << factor_text(r.ratio()) << std::setw(12) << (r.ours_1t ? time_text(r.ours_1t->median) : "-") << std::setw(9)
        << factor_text(r.speedup()) << (r.peer_1t ? time_text(r.peer_1t->median) : "-") << "\n";
  }
  for (const Row& r : b.rows) {
    if (!r.note.empty()) out << "  " << r.label << ": " << r.note << "\n";
    if (!r.peer_note.empty()) out << "  " << r.label << " peer: " << r.peer_note << "\n";
  }
  for (const std::string& n : b.notes) out << "  note: " << n << "\n";
  for (const Target& t : targets(b)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "  target %-44s %.2f (%s %.1f: %s", t.what.c_str(), t.value,
                  t.at_most ? "<=" : ">=", t.limit, t.met() ? "met" : "not met");
    out << buf;
    if (t.milestone > 0)
      out << "; milestone " << (t.at_most ? "<= " : ">= ") << t.milestone << ": "
          << (t.milestone_met() ? "met" : "not met");
    out << ")\n";
  }
}

nlohmann::json bench_json(const SceneBench& b) {
  nlohmann::json rows = nlohmann::json::array();
  for (const Row& r : b.rows) {
    nlohmann::json j = {{"loop", r.loop}, {"label", r.label}, {"ours", stats_json(r.ours, r.ours_time)}};
    j["ours_1thread"] = r.ours_1t ? stats_json(r.ours, *r.ours_1t) : nlohmann::json(nullptr);
    j["peer"] = r.peer_time ? stats_json(r.peer, *r.peer_time) : nlohmann::json(nullptr);
    j["peer_1thread"] = r.peer_1t ? stats_json(r.peer, *r.peer_1t) : nlohmann::json(nullptr);
    if (!r.peer.empty() && !r.peer_time) j["peer_missing"] = r.peer;
    j["ratio"] = r.ratio() ? nlohmann::json(*r.ratio()) : nlohmann::json(nullptr);
    j["speedup"] = r.speedup() ? nlohmann::json(*r.speedup()) : nlohmann::json(nullptr);
    if (!r.peer_note.empty()) j["peer_note"] = r.peer_note;
    if (!r.note.empty()) j["note"] = r.note;
    rows.push_back(j);
  }
  nlohmann::json t = nlohmann::json::array();
  for (const Target& x : targets(b)) {
    nlohmann::json j = {
        {"what", x.what}, {"value", x.value}, {"limit", x.limit}, {"at_most", x.at_most}, {"met", x.met()}};
    if (x.milestone > 0) j["milestone"] = {{"limit", x.milestone}, {"met", x.milestone_met()}};
    t.push_back(j);
  }
  return {{"scene", b.scene},   {"triangles", b.triangles}, {"spheres", b.spheres}, {"width", b.width},
          {"height", b.height}, {"threads", b.threads},     {"rows", rows},         {"targets", t},
          {"notes", b.notes}};
}

std::string csv_header() {
  return "scene,triangles,width,height,threads,loop,ours,ours_median_s,ours_min_s,ours_max_s,peer,peer_median_s,"
         "peer_min_s,peer_max_s,ratio,ours_1thread_median_s,speedup,peer_1thread_median_s\n";
}

std::string csv_rows(const SceneBench& b) {
  std::ostringstream out;
  out << std::setprecision(6);
  auto opt = [](std::optional<double> v) { return v ? std::to_string(*v) : std::string(); };
  auto quoted = [](const std::string& s) { return "\"" + s + "\""; };
  for (const Row& r : b.rows) {
    out << quoted(b.scene) << "," << b.triangles << "," << b.width << "," << b.height << "," << b.threads << ","
        << r.loop << "," << quoted(r.ours) << "," << r.ours_time.median << "," << r.ours_time.min << ","
        << r.ours_time.max << "," << quoted(r.peer) << ",";
    if (r.peer_time)
      out << r.peer_time->median << "," << r.peer_time->min << "," << r.peer_time->max;
    else
      out << ",,";
    out << "," << opt(r.ratio()) << "," << (r.ours_1t ? std::to_string(r.ours_1t->median) : "") << ","
        << opt(r.speedup()) << "," << (r.peer_1t ? std::to_string(r.peer_1t->median) : "") << "\n";
  }
  return out.str();
}

}  // namespace rastray::bench
