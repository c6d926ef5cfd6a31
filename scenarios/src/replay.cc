#include "replay.h"

#include <cctype>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "naobox/render/look.h"
#include "naobox/robots/robot_model.h"
#include "naobox/scenarios/scenario.h"
#include "scene_builder.h"

namespace naobox::scenarios {
namespace {

using Json = nlohmann::ordered_json;

// RFC 4648 base64 of the floats' bytes (little-endian IEEE 754, as the
// page's Float32Array reads them on every platform naobox runs on).
std::string Base64(const std::vector<float>& values) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  const size_t n = values.size() * sizeof(float);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (size_t i = 0; i < n; i += 3) {
    const unsigned v = bytes[i] << 16 | (i + 1 < n ? bytes[i + 1] << 8 : 0) | (i + 2 < n ? bytes[i + 2] : 0);
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += i + 1 < n ? kAlphabet[v >> 6 & 63] : '=';
    out += i + 2 < n ? kAlphabet[v & 63] : '=';
  }
  return out;
}

Json Floats(std::initializer_list<double> values) {
  Json a = Json::array();
  for (double v : values) a.push_back(static_cast<float>(v));
  return a;
}

Json ShapeJson(const render::Primitive& p, const Eigen::Isometry3d& X_LS) {
  Json s;
  switch (p.type) {
    case render::PrimitiveType::kBox:
      s["type"] = "box";
      s["size_m"] = Floats({p.box_size_m.x(), p.box_size_m.y(), p.box_size_m.z()});
      break;
    case render::PrimitiveType::kSphere:
      s["type"] = "sphere";
      s["radius_m"] = static_cast<float>(p.radius_m);
      break;
    case render::PrimitiveType::kCylinder:
      s["type"] = "cylinder";  // along the local z axis
      s["radius_m"] = static_cast<float>(p.radius_m);
      s["length_m"] = static_cast<float>(p.length_m);
      break;
  }
  const Eigen::Quaterniond q(X_LS.linear());
  const Eigen::Vector3d t = X_LS.translation();
  s["pose"] = Floats({t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()});
  s["color"] = Floats({p.color.r, p.color.g, p.color.b});
  return s;
}

// JSON text that cannot end the <script> element it sits in: a '<' can
// only be inside a JSON string, where \u003c means the same.
std::string JsonForScript(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}


std::string HtmlText(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

// The bundle goes in as it is: esbuild already escapes "</script" in the
// strings it writes, and this says so if that ever changes.
void CheckReplayBundle(const std::string& bundle) {
  std::string lower(bundle);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos) {
    throw std::runtime_error("the replay bundle holds '</script' or '<!--' and cannot be inlined");
  }
}

ReplayRecorder::ReplayRecorder(const arena::Arena& arena, render::CameraPreset camera, double aspect,
                               std::string title)
    : camera_(camera), aspect_(aspect), title_(std::move(title)) {
  Record(arena);
}

void ReplayRecorder::Step(const arena::Arena& arena) {
  const double half_step = 0.5 * arena.def().physics.step_s;
  while (arena.time_s() + half_step >= static_cast<double>(times_s_.size()) / kReplayRate_hz) Record(arena);
}

void ReplayRecorder::Record(const arena::Arena& arena) {
  times_s_.push_back(arena.time_s());
  for (int r = 0; r < 2; ++r) {
    const robots::RobotModel& model = arena.model(r);
    const arena::RobotState& s = arena.state(r);
    for (size_t l = 0; l < model.links().size(); ++l) {
      if (model.links()[l].visuals.empty()) continue;
      const Eigen::Isometry3d& X_WL = s.kin.X_WL[l];
      const Eigen::Quaterniond q(X_WL.linear());
      const Eigen::Vector3d t = X_WL.translation();
      for (double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()}) poses_.push_back(static_cast<float>(v));
    }
  }
  const render::CameraView view = render::FitCamera(camera_, BuildScene(arena, title_), aspect_);
  for (const Eigen::Vector3d& v : {view.p_WE, view.p_WT, view.up_W}) {
    for (int i = 0; i < 3; ++i) cameras_.push_back(static_cast<float>(v[i]));
  }
  cameras_.push_back(static_cast<float>(view.fov_y_rad));
}

std::string ReplayRecorder::Html(const arena::Arena& arena, const std::string& report_json,
                                 const std::string& bundle) const {
  Json data;
  data["format"] = "naobox-replay-1";
  data["title"] = title_;
  data["rate_hz"] = kReplayRate_hz;
  data["camera"] = std::string(render::CameraPresetName(camera_));
  data["aspect"] = aspect_;
  const render::Scene start = BuildScene(arena, title_);
  const render::Lighting& lighting = render::FrameLighting();
  data["look"] = {{"to_light", Floats({lighting.to_light_W.x(), lighting.to_light_W.y(), lighting.to_light_W.z()})},
                  {"ambient", lighting.ambient},
                  {"ambient_sky", lighting.ambient_sky},
                  {"diffuse", lighting.diffuse},
                  {"clear_srgb", lighting.clear_srgb}};
  Json ring = Json::array();
  for (const render::Primitive& p : render::RingPrimitives(start.ring)) ring.push_back(ShapeJson(p, p.X_WP));
  data["ring_shapes"] = ring;
  data["markers"] = {{"min_impulse_n_s", kMarkerMinImpulse_n_s},
                     {"persistence_s", kMarkerPersistence_s},
                     // A blow's figure is final this long after its impact (or when its contact ends).
                     {"push_baseline_s", arena::kPushBaseline_s},
                     {"radius_m", render::Marker{}.radius_m}};
  // The shapes per link, placed in the link frame: the scene's primitives
  // come in the same order as the links' visuals, so each one's colour is
  // the frame's.
  Json links = Json::array();
  size_t primitive = 0;
  for (int r = 0; r < 2; ++r) {
    const robots::RobotModel& model = arena.model(r);
    for (const robots::Link& link : model.links()) {
      if (link.visuals.empty()) continue;
      Json shapes = Json::array();
      for (const robots::Shape& shape : link.visuals) {
        shapes.push_back(ShapeJson(start.primitives.at(primitive++), shape.X_LS));
      }
      links.push_back({{"robot", kRobotNames[r]}, {"link", link.name}, {"shapes", shapes}});
    }
  }
  data["links"] = links;
  data["times_s"] = times_s_;
  data["poses"] = Base64(poses_);
  data["cameras"] = Base64(cameras_);
  data["report"] = Json::parse(report_json);

  std::string html;
  html += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>naobox replay: " + HtmlText(title_) + "</title>\n</head>\n<body>\n";
  html += "<script type=\"application/json\" id=\"naobox-replay-data\">";
  html += JsonForScript(data.dump());
  html += "</script>\n<script>\n";
  CheckReplayBundle(bundle);
  html += bundle;
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace naobox::scenarios
