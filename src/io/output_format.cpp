#include "output_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "seventeen_digits.hpp"
#include "viabot/io/output_error.hpp"

namespace viabot::output_format {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw OutputError(where + ": " + what);
}

const json& member(const json& j, const char* key, const std::string& where) {
  if (!j.is_object()) bad(where, "must be a JSON object");
  auto it = j.find(key);
  if (it == j.end()) bad(where, std::string("missing key '") + key + "'");
  return *it;
}

double number(const json& j, const std::string& where) {
  if (!j.is_number()) bad(where, "must be a number, got " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v)) bad(where, "must be finite");
  return v;
}

std::string text(const json& j, const std::string& where) {
  if (!j.is_string()) bad(where, "must be a string, got " + j.dump());
  return j.get<std::string>();
}

bool boolean(const json& j, const std::string& where) {
  if (!j.is_boolean()) bad(where, "must be true or false, got " + j.dump());
  return j.get<bool>();
}

const json& array(const json& j, const std::string& where) {
  if (!j.is_array()) bad(where, "must be an array, got " + j.dump().substr(0, 60));
  return j;
}

// An array of fixed-size number tuples, e.g. [[x, y], ...].
std::vector<std::vector<double>> tuples(const json& j, std::size_t n, const std::string& where) {
  std::vector<std::vector<double>> out;
  const json& a = array(j, where);
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string w = where + "[" + std::to_string(i) + "]";
    if (!a[i].is_array() || a[i].size() != n)
      bad(w, "must be an array of " + std::to_string(n) + " numbers, got " + a[i].dump());
    std::vector<double> row;
    for (std::size_t k = 0; k < n; ++k) row.push_back(number(a[i][k], w));
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<Vector2> points(const json& j, const std::string& where) {
  std::vector<Vector2> out;
  for (const auto& r : tuples(j, 2, where)) out.emplace_back(r[0], r[1]);
  return out;
}

json points_json(const std::vector<Vector2>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back({p.x(), p.y()});
  return a;
}

// Optional array member: missing means empty.
const json* optional_array(const json& j, const char* key, const std::string& where) {
  auto it = j.find(key);
  if (it == j.end()) return nullptr;
  return &array(*it, where + ": '" + key + "'");
}

void require_finite(double v, const std::string& what, const char* field) {
  if (!std::isfinite(v))
    throw NonFiniteValueError(what + ": field '" + field + "' is " + (std::isnan(v) ? "NaN" : "infinite") +
                              "; output files hold finite numbers only");
}

void require_finite(const std::vector<Vector2>& pts, const std::string& what, const char* field) {
  for (const auto& p : pts) {
    require_finite(p.x(), what, field);
    require_finite(p.y(), what, field);
  }
}

}  // namespace

void append_double(std::string& out, double value) {
  char buf[kSeventeenDigitsBuffer];
  out.append(buf, write_seventeen_digits(buf, value));
}

void append_field(std::string& out, std::string_view field) {
  // One pass with four comparisons a character: find_first_of() searched
  // the set once per character, 150 instructions a name.
  const bool plain = std::none_of(field.begin(), field.end(),
                                  [](char c) { return c == ',' || c == '"' || c == '\r' || c == '\n'; });
  if (plain) {
    out.append(field);
    return;
  }
  out.push_back('"');
  for (char c : field) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
}

std::vector<CsvRecord> parse_csv(std::string_view s, const std::string& file) {
  std::vector<CsvRecord> records;
  std::size_t i = 0;
  int line = 1;
  while (i < s.size()) {
    CsvRecord rec;
    rec.line = line;
    std::string field;
    bool end_of_record = false;
    while (!end_of_record) {
      field.clear();
      if (i < s.size() && s[i] == '"') {
        ++i;
        for (;;) {
          if (i >= s.size()) bad(file + ":" + std::to_string(rec.line), "unterminated quoted field");
          if (s[i] == '"') {
            if (i + 1 < s.size() && s[i + 1] == '"') {
              field.push_back('"');
              i += 2;
              continue;
            }
            ++i;
            break;
          }
          if (s[i] == '\n') ++line;
          field.push_back(s[i++]);
        }
        if (i < s.size() && s[i] != ',' && s[i] != '\n' && s[i] != '\r')
          bad(file + ":" + std::to_string(line), "unexpected character after a closing quote");
      } else {
        while (i < s.size() && s[i] != ',' && s[i] != '\n' && s[i] != '\r') {
          if (s[i] == '"') bad(file + ":" + std::to_string(line), "stray double quote in an unquoted field");
          field.push_back(s[i++]);
        }
      }
      rec.fields.push_back(field);
      if (i >= s.size()) {
        end_of_record = true;
      } else if (s[i] == ',') {
        ++i;
      } else {
        if (s[i] == '\r') ++i;
        if (i < s.size() && s[i] == '\n') ++i;
        ++line;
        end_of_record = true;
      }
    }
    records.push_back(std::move(rec));
  }
  return records;
}

double parse_double(const std::string& t, const std::string& file, int line, std::string_view name) {
  double v = 0.0;
  const char* first = t.data();
  const char* last = t.data() + t.size();
  auto res = std::from_chars(first, last, v, std::chars_format::general);
  if (t.empty() || res.ec != std::errc() || res.ptr != last || !std::isfinite(v))
    bad(file + ":" + std::to_string(line),
        "field '" + std::string(name) + "' is '" + t + "', expected a finite decimal number");
  return v;
}

std::string read_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw OutputError("cannot open '" + file + "' for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw OutputError("cannot read '" + file + "'");
  return ss.str();
}

json to_json(const SetSnapshot& s) {
  json j = json::object();
  j["robot"] = s.robot;
  j["behavior"] = s.behavior;
  j["role"] = to_string(s.role);
  j["t"] = s.t;
  j["vertices"] = points_json(s.vertices);
  j["unbounded"] = s.unbounded;
  j["clip"] = {s.clip.x_min, s.clip.y_min, s.clip.x_max, s.clip.y_max};
  return j;
}

namespace {

void append_json_number(std::string& out, double value) {
  char buf[64];  // the library's formatter needs at most 25 bytes for a double
  char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, end);
}

// dump()'s string: quoted, with the double quote, the backslash and control
// characters escaped and the rest as it is (checked to be UTF-8). Names are
// nearly always plain printable ASCII, which needs neither: those are
// written here, the others by dump() itself.
void append_json_string(std::string& out, std::string_view s) {
  const bool plain =
      std::all_of(s.begin(), s.end(), [](char c) { return c >= 0x20 && c < 0x7f && c != '"' && c != '\\'; });
  if (!plain) {
    out += json(s).dump();
    return;
  }
  out.push_back('"');
  out.append(s);
  out.push_back('"');
}

}  // namespace

void append_json(std::string& out, const SetSnapshot& s) {
  // The members in to_json()'s tree order: its object is a std::map.
  out += "{\"behavior\":";
  append_json_string(out, s.behavior);
  out += ",\"clip\":[";
  append_json_number(out, s.clip.x_min);
  out.push_back(',');
  append_json_number(out, s.clip.y_min);
  out.push_back(',');
  append_json_number(out, s.clip.x_max);
  out.push_back(',');
  append_json_number(out, s.clip.y_max);
  out += "],\"robot\":";
  append_json_string(out, s.robot);
  out += ",\"role\":";
  append_json_string(out, to_string(s.role));
  out += ",\"t\":";
  append_json_number(out, s.t);
  out += s.unbounded ? ",\"unbounded\":true" : ",\"unbounded\":false";
  out += ",\"vertices\":[";
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    out += i == 0 ? "[" : ",[";
    append_json_number(out, s.vertices[i].x());
    out.push_back(',');
    append_json_number(out, s.vertices[i].y());
    out.push_back(']');
  }
  out += "]}";
}

json to_json(const SceneOverlay& scene) {
  json j = json::object();
  json po = json::array();
  for (const auto& o : scene.point_obstacles)
    po.push_back({{"center", {o.center.x(), o.center.y()}}, {"safety_distance", o.safety_distance}});
  json pg = json::array();
  for (const auto& o : scene.polygon_obstacles)
    pg.push_back({{"vertices", points_json(o.vertices)}, {"safety_distance", o.safety_distance}});
  json rt = json::array();
  for (const auto& r : scene.routes)
    rt.push_back({{"robot", r.robot},
                  {"waypoints", points_json(r.waypoints)},
                  {"closed", r.closed},
                  {"corridor_width", r.corridor_width}});
  json in = json::array();
  for (const auto& it : scene.intruders) {
    json path = json::array();
    for (const auto& p : it.path) path.push_back({p.t, p.p.x(), p.p.y()});
    json est = json::array();
    for (const auto& e : it.estimates) est.push_back({e.t, e.p.x(), e.p.y(), e.radius});
    in.push_back({{"name", it.name}, {"path", path}, {"estimates", est}});
  }
  json fl = json::array();
  for (const auto& l : scene.formation_links) fl.push_back({{"leader", l.leader}, {"follower", l.follower}});
  j["point_obstacles"] = po;
  j["polygon_obstacles"] = pg;
  j["routes"] = rt;
  j["intruders"] = in;
  j["formation_links"] = fl;
  return j;
}

SetSnapshot set_from_json(const json& j, const std::string& where) {
  SetSnapshot s;
  s.robot = text(member(j, "robot", where), where + ": 'robot'");
  s.behavior = text(member(j, "behavior", where), where + ": 'behavior'");
  const std::string role = text(member(j, "role", where), where + ": 'role'");
  if (role == "soft") {
    s.role = SetRole::kSoft;
  } else if (role == "hard") {
    s.role = SetRole::kHard;
  } else {
    bad(where + ": 'role'", "is '" + role + "', expected 'soft' or 'hard'");
  }
  s.t = number(member(j, "t", where), where + ": 't'");
  s.vertices = points(member(j, "vertices", where), where + ": 'vertices'");
  s.unbounded = boolean(member(j, "unbounded", where), where + ": 'unbounded'");
  if (auto it = j.find("clip"); it != j.end()) {
    const auto c = tuples(json::array({*it}), 4, where + ": 'clip'");
    s.clip = Box2{c[0][0], c[0][1], c[0][2], c[0][3]};
  }
  return s;
}

SceneOverlay scene_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) bad(where, "must be a JSON object");
  SceneOverlay scene;
  if (const json* a = optional_array(j, "point_obstacles", where)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = where + ": point_obstacles[" + std::to_string(i) + "]";
      const auto c = tuples(json::array({member((*a)[i], "center", w)}), 2, w + ": 'center'");
      scene.point_obstacles.push_back(
          {Vector2(c[0][0], c[0][1]), number(member((*a)[i], "safety_distance", w), w + ": 'safety_distance'")});
    }
  }
  if (const json* a = optional_array(j, "polygon_obstacles", where)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = where + ": polygon_obstacles[" + std::to_string(i) + "]";
      PolygonObstacle o;
      o.vertices = points(member((*a)[i], "vertices", w), w + ": 'vertices'");
      if (auto it = (*a)[i].find("safety_distance"); it != (*a)[i].end())
        o.safety_distance = number(*it, w + ": 'safety_distance'");
      scene.polygon_obstacles.push_back(std::move(o));
    }
  }
  if (const json* a = optional_array(j, "routes", where)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = where + ": routes[" + std::to_string(i) + "]";
      const json& r = (*a)[i];
      WaypointRoute route;
      route.waypoints = points(member(r, "waypoints", w), w + ": 'waypoints'");
      if (auto it = r.find("robot"); it != r.end()) route.robot = text(*it, w + ": 'robot'");
      if (auto it = r.find("closed"); it != r.end()) route.closed = boolean(*it, w + ": 'closed'");
      if (auto it = r.find("corridor_width"); it != r.end())
        route.corridor_width = number(*it, w + ": 'corridor_width'");
      scene.routes.push_back(std::move(route));
    }
  }
  if (const json* a = optional_array(j, "intruders", where)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = where + ": intruders[" + std::to_string(i) + "]";
      const json& r = (*a)[i];
      IntruderTrack track;
      if (auto it = r.find("name"); it != r.end()) track.name = text(*it, w + ": 'name'");
      if (auto it = r.find("path"); it != r.end())
        for (const auto& p : tuples(*it, 3, w + ": 'path'")) track.path.push_back({p[0], Vector2(p[1], p[2])});
      if (auto it = r.find("estimates"); it != r.end())
        for (const auto& p : tuples(*it, 4, w + ": 'estimates'"))
          track.estimates.push_back({p[0], Vector2(p[1], p[2]), p[3]});
      scene.intruders.push_back(std::move(track));
    }
  }
  if (const json* a = optional_array(j, "formation_links", where)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = where + ": formation_links[" + std::to_string(i) + "]";
      scene.formation_links.push_back({text(member((*a)[i], "leader", w), w + ": 'leader'"),
                                       text(member((*a)[i], "follower", w), w + ": 'follower'")});
    }
  }
  return scene;
}

void check_finite(const SetSnapshot& s, const std::string& what) {
  require_finite(s.t, what, "t");
  require_finite(s.vertices, what, "vertices");
  for (double c : {s.clip.x_min, s.clip.y_min, s.clip.x_max, s.clip.y_max}) require_finite(c, what, "clip");
}

bool is_finite(const SetSnapshot& s) {
  const auto finite_point = [](const Vector2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); };
  return std::isfinite(s.t) && std::all_of(s.vertices.begin(), s.vertices.end(), finite_point) &&
         std::isfinite(s.clip.x_min) && std::isfinite(s.clip.y_min) && std::isfinite(s.clip.x_max) &&
         std::isfinite(s.clip.y_max);
}

void check_finite(const SceneOverlay& scene, const std::string& what) {
  for (const auto& o : scene.point_obstacles) {
    require_finite(o.center.x(), what, "point_obstacles.center");
    require_finite(o.center.y(), what, "point_obstacles.center");
    require_finite(o.safety_distance, what, "point_obstacles.safety_distance");
  }
  for (const auto& o : scene.polygon_obstacles) {
    require_finite(o.vertices, what, "polygon_obstacles.vertices");
    require_finite(o.safety_distance, what, "polygon_obstacles.safety_distance");
  }
  for (const auto& r : scene.routes) {
    require_finite(r.waypoints, what, "routes.waypoints");
    require_finite(r.corridor_width, what, "routes.corridor_width");
  }
  for (const auto& it : scene.intruders) {
    for (const auto& p : it.path) {
      require_finite(p.t, what, "intruders.path");
      require_finite(p.p.x(), what, "intruders.path");
      require_finite(p.p.y(), what, "intruders.path");
    }
    for (const auto& e : it.estimates) {
      require_finite(e.t, what, "intruders.estimates");
      require_finite(e.p.x(), what, "intruders.estimates");
      require_finite(e.p.y(), what, "intruders.estimates");
      require_finite(e.radius, what, "intruders.estimates");
    }
  }
}

void check_finite(const json& j, const std::string& what) {
  if (j.is_number_float()) {
    if (!std::isfinite(j.get<double>()))
      throw NonFiniteValueError(what + ": holds a non-finite number; output files hold finite numbers only");
  } else if (j.is_structured()) {
    for (const auto& [key, value] : j.items()) check_finite(value, what + "." + key);
  }
}

}  // namespace viabot::output_format
