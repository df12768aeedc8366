#include "liondance/animator/motion_io.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <string>

#include "liondance/base/atomic_file.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"

namespace liondance {

namespace {

constexpr const char* kFormat = "liondance-motion/1";

// Positions are written to 0.01 mm, rotations to 1e-7: far below what any
// check or picture can tell, and it keeps the file a third of the size.
double rounded(double v, double scale) {
  const double r = std::round(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // never "-0.0"
}

template <class Json>
Json point(const glm::dvec3& p) {
  return Json::array({rounded(p.x, 1e5), rounded(p.y, 1e5), rounded(p.z, 1e5)});
}

template <class Json>
Json contact(PoleIndex pole) {
  return pole == kNoPole ? Json(nullptr) : Json(pole);
}

template <class Json>
Json dancerToJson(const DancerPose& pose) {
  Json joints = Json::array();
  for (const glm::dvec3& p : pose.joints) joints.push_back(point<Json>(p));
  Json contacts = Json::object();
  contacts["left"] = contact<Json>(pose.contact_left);
  contacts["right"] = contact<Json>(pose.contact_right);
  Json dancer = Json::object();
  dancer["joints"] = std::move(joints);
  dancer["contact"] = std::move(contacts);
  return dancer;
}

/// The document, keys in the contract's order when Json keeps insertion order.
template <class Json>
Json buildDocument(const Motion& motion) {
  Json joints = Json::array();
  for (const char* name : kJointNames) joints.push_back(name);
  Json bones = Json::array();
  for (const Bone& b : kBones) bones.push_back(Json::array({kJointNames[b.parent], kJointNames[b.child]}));

  Json events = Json::array();
  for (const MotionEvent& e : motion.events) {
    Json event = Json::object();
    event["frame"] = e.frame;
    event["move"] = e.move;
    event["type"] = e.type;
    event["phase"] = e.phase;
    events.push_back(std::move(event));
  }

  Json frames = Json::array();
  for (const MotionFrame& f : motion.frames) {
    Json body = Json::array();
    for (const glm::dvec3& p : f.body) body.push_back(point<Json>(p));
    const glm::dquat& q = f.lion_head.rotation;
    Json lion = Json::object();
    lion["position"] = point<Json>(f.lion_head.position);
    lion["rotation"] =
        Json::array({rounded(q.x, 1e7), rounded(q.y, 1e7), rounded(q.z, 1e7), rounded(q.w, 1e7)});
    Json frame = Json::object();
    frame["time"] = rounded(f.time, 1e9);
    frame["head"] = dancerToJson<Json>(f.head);
    frame["tail"] = dancerToJson<Json>(f.tail);
    frame["lion_head"] = std::move(lion);
    frame["body"] = std::move(body);
    frames.push_back(std::move(frame));
  }
  Json doc = Json::object();
  doc["format"] = kFormat;
  doc["scene"] = motion.scene;
  doc["fps"] = motion.fps;
  doc["frame_count"] = motion.frames.size();
  doc["duration"] = motion.frames.empty() ? 0.0 : rounded(motion.frames.back().time, 1e9);
  doc["joints"] = std::move(joints);
  doc["bones"] = std::move(bones);
  doc["events"] = std::move(events);
  doc["frames"] = std::move(frames);
  return doc;
}

// --- reading ---------------------------------------------------------------

glm::dvec3 pointAt(const nlohmann::json& v, const std::string& file, const std::string& pointer) {
  if (!v.is_array() || v.size() != 3)
    throw InputError(file, pointer, "must be an array of 3 numbers [x, y, z]");
  return {finiteNumberAt(v[0], file, childPointer(pointer, 0)),
          finiteNumberAt(v[1], file, childPointer(pointer, 1)),
          finiteNumberAt(v[2], file, childPointer(pointer, 2))};
}

const nlohmann::json& member(const nlohmann::json& object, const std::string& key, const std::string& file,
                             const std::string& pointer) {
  if (!object.is_object()) throw InputError(file, pointer, "must be an object");
  auto it = object.find(key);
  if (it == object.end()) throw InputError(file, childPointer(pointer, key), "is missing");
  return *it;
}

PoleIndex contactAt(const nlohmann::json& v, const std::string& file, const std::string& pointer) {
  if (v.is_null()) return kNoPole;
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > INT32_MAX)
    throw InputError(file, pointer, "must be a pole index (an integer >= 0) or null");
  return static_cast<PoleIndex>(v.get<std::int64_t>());
}

DancerPose dancerFromJson(const nlohmann::json& v, const std::string& file, const std::string& pointer) {
  DancerPose pose;
  const std::string jp = childPointer(pointer, "joints");
  const nlohmann::json& joints = member(v, "joints", file, pointer);
  if (!joints.is_array() || joints.size() != kJointCount)
    throw InputError(file, jp, "must list " + std::to_string(kJointCount) + " joint positions");
  for (std::size_t i = 0; i < kJointCount; ++i)
    pose.joints[i] = pointAt(joints[i], file, childPointer(jp, i));
  const std::string cp = childPointer(pointer, "contact");
  const nlohmann::json& c = member(v, "contact", file, pointer);
  pose.contact_left = contactAt(member(c, "left", file, cp), file, childPointer(cp, "left"));
  pose.contact_right = contactAt(member(c, "right", file, cp), file, childPointer(cp, "right"));
  return pose;
}

}  // namespace

nlohmann::json motionToJson(const Motion& motion) { return buildDocument<nlohmann::json>(motion); }

Motion motionFromJson(const nlohmann::json& document, const std::string& file) {
  if (!document.is_object()) throw InputError(file, "", "a motion document must be a JSON object");
  const nlohmann::json& format = member(document, "format", file, "");
  if (format != kFormat)
    throw InputError(file, "/format", std::string("must be \"") + kFormat + "\", found " + format.dump());

  Motion m;
  const nlohmann::json& scene = member(document, "scene", file, "");
  if (!scene.is_string()) throw InputError(file, "/scene", "must be a string");
  m.scene = scene.get<std::string>();
  m.fps = finiteNumberAt(member(document, "fps", file, ""), file, "/fps");
  if (!(m.fps > 0.0)) throw InputError(file, "/fps", "must be > 0");

  const nlohmann::json& joints = member(document, "joints", file, "");
  if (!joints.is_array() || joints.size() != kJointCount)
    throw InputError(file, "/joints", "must list the " + std::to_string(kJointCount) + " joint names");
  for (std::size_t i = 0; i < kJointCount; ++i)
    if (joints[i] != kJointNames[i])
      throw InputError(file, childPointer("/joints", i), std::string("must be \"") + kJointNames[i] + "\"");

  const nlohmann::json& events = member(document, "events", file, "");
  if (!events.is_array()) throw InputError(file, "/events", "must be an array");
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::string p = childPointer("/events", i);
    MotionEvent e;
    const auto integer = [&](const char* key) {
      const nlohmann::json& v = member(events[i], key, file, p);
      if (!v.is_number_integer()) throw InputError(file, childPointer(p, key), "must be an integer");
      return static_cast<int>(v.get<std::int64_t>());
    };
    e.frame = integer("frame");
    e.move = integer("move");
    e.phase = integer("phase");
    const nlohmann::json& type = member(events[i], "type", file, p);
    if (!type.is_string()) throw InputError(file, childPointer(p, "type"), "must be a string");
    e.type = type.get<std::string>();
    m.events.push_back(e);
  }

  const nlohmann::json& frames = member(document, "frames", file, "");
  if (!frames.is_array()) throw InputError(file, "/frames", "must be an array");
  const nlohmann::json& count = member(document, "frame_count", file, "");
  if (!count.is_number_integer() || count.get<std::int64_t>() != static_cast<std::int64_t>(frames.size()))
    throw InputError(
        file, "/frame_count",
        "must be an integer equal to the number of frames (" + std::to_string(frames.size()) + ")");
  m.frames.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string p = childPointer("/frames", i);
    const nlohmann::json& f = frames[i];
    MotionFrame frame;
    frame.time = finiteNumberAt(member(f, "time", file, p), file, childPointer(p, "time"));
    frame.head = dancerFromJson(member(f, "head", file, p), file, childPointer(p, "head"));
    frame.tail = dancerFromJson(member(f, "tail", file, p), file, childPointer(p, "tail"));
    const std::string lp = childPointer(p, "lion_head");
    const nlohmann::json& lion = member(f, "lion_head", file, p);
    frame.lion_head.position =
        pointAt(member(lion, "position", file, lp), file, childPointer(lp, "position"));
    const std::string rp = childPointer(lp, "rotation");
    const nlohmann::json& r = member(lion, "rotation", file, lp);
    if (!r.is_array() || r.size() != 4) throw InputError(file, rp, "must be a quaternion [x, y, z, w]");
    frame.lion_head.rotation = glm::dquat(
        finiteNumberAt(r[3], file, childPointer(rp, 3)), finiteNumberAt(r[0], file, childPointer(rp, 0)),
        finiteNumberAt(r[1], file, childPointer(rp, 1)), finiteNumberAt(r[2], file, childPointer(rp, 2)));
    const std::string bp = childPointer(p, "body");
    const nlohmann::json& body = member(f, "body", file, p);
    if (!body.is_array()) throw InputError(file, bp, "must be an array of points");
    for (std::size_t k = 0; k < body.size(); ++k)
      frame.body.push_back(pointAt(body[k], file, childPointer(bp, k)));
    m.frames.push_back(std::move(frame));
  }
  return m;
}

Motion loadMotion(const std::string& path) { return motionFromJson(readJsonFile(path), path); }

namespace {

// The frames are most of the file: they are written directly, with the same
// rounding as motionToJson, rather than through a JSON tree.
class FrameWriter {
 public:
  explicit FrameWriter(std::string& out) : out_(out) {}

  /// `v` rounded to `digits` decimals, without trailing zeros ("2.5", "0.0").
  void number(double v, int digits) {
    const double scale = digits == 5 ? 1e5 : digits == 7 ? 1e7 : 1e9;
    const double r = rounded(v, scale);
    char buf[64];
    const auto result = std::to_chars(buf, buf + sizeof buf, r, std::chars_format::fixed, digits);
    char* end = result.ptr;
    while (end > buf + 1 && end[-1] == '0' && end[-2] != '.') --end;
    out_.append(buf, end);
  }
  void point(const glm::dvec3& p) {
    out_ += '[';
    number(p.x, 5);
    out_ += ',';
    number(p.y, 5);
    out_ += ',';
    number(p.z, 5);
    out_ += ']';
  }
  void contact(PoleIndex pole) { out_ += pole == kNoPole ? std::string("null") : std::to_string(pole); }
  void dancer(const DancerPose& pose) {
    out_ += "{\"joints\":[";
    for (std::size_t i = 0; i < pose.joints.size(); ++i) {
      if (i) out_ += ',';
      point(pose.joints[i]);
    }
    out_ += "],\"contact\":{\"left\":";
    contact(pose.contact_left);
    out_ += ",\"right\":";
    contact(pose.contact_right);
    out_ += "}}";
  }
  void frame(const MotionFrame& f) {
    out_ += "{\"time\":";
    number(f.time, 9);
    out_ += ",\"head\":";
    dancer(f.head);
    out_ += ",\"tail\":";
    dancer(f.tail);
    out_ += ",\"lion_head\":{\"position\":";
    point(f.lion_head.position);
    out_ += ",\"rotation\":[";
    const glm::dquat& q = f.lion_head.rotation;
    number(q.x, 7);
    out_ += ',';
    number(q.y, 7);
    out_ += ',';
    number(q.z, 7);
    out_ += ',';
    number(q.w, 7);
    out_ += "]},\"body\":[";
    for (std::size_t i = 0; i < f.body.size(); ++i) {
      if (i) out_ += ',';
      point(f.body[i]);
    }
    out_ += "]}";
  }

 private:
  std::string& out_;
};

}  // namespace

std::string motionToText(const Motion& motion) {
  // Keys in the contract's order, one frame per line: the file stays
  // readable and diffs stay small.
  Motion header;
  header.scene = motion.scene;
  header.fps = motion.fps;
  header.events = motion.events;
  const nlohmann::ordered_json doc = buildDocument<nlohmann::ordered_json>(header);
  std::string text = "{\n";
  for (const auto& [key, value] : doc.items()) {
    if (key == "frames") continue;
    const nlohmann::ordered_json& v =
        key == "frame_count" ? nlohmann::ordered_json(motion.frames.size())
        : key == "duration"
            ? nlohmann::ordered_json(motion.frames.empty() ? 0.0 : rounded(motion.frames.back().time, 1e9))
            : value;
    text += "  \"" + key + "\": " + v.dump() + ",\n";
  }
  text.reserve(text.size() + motion.frames.size() * 2000);
  text += "  \"frames\": [";
  FrameWriter writer(text);
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    text += i ? ",\n    " : "\n    ";
    writer.frame(motion.frames[i]);
  }
  text += motion.frames.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return text;
}

void saveMotion(const std::string& path, const Motion& motion) {
  writeFileAtomically(path, motionToText(motion));
}

}  // namespace liondance
