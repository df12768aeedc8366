#include "liondance/animator/motion_io.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <string>

#include "liondance/planner/atomic_file.h"
#include "liondance/planner/input_error.h"
#include "liondance/planner/json_fields.h"

namespace liondance {

namespace {

constexpr const char* kFormat = "liondance-motion/1";

// Positions are written to 0.01 mm, rotations to 1e-7: far below what any
// check or picture can tell, and it keeps the file a third of the size.
double rounded(double v, double scale) {
  const double r = std::round(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // never "-0.0"
}

nlohmann::json point(const glm::dvec3& p) {
  return nlohmann::json::array({rounded(p.x, 1e5), rounded(p.y, 1e5), rounded(p.z, 1e5)});
}

nlohmann::json contact(PoleIndex pole) {
  return pole == kNoPole ? nlohmann::json(nullptr) : nlohmann::json(pole);
}

nlohmann::json dancerToJson(const DancerPose& pose) {
  nlohmann::json joints = nlohmann::json::array();
  for (const glm::dvec3& p : pose.joints) joints.push_back(point(p));
  return {{"joints", std::move(joints)},
          {"contact", {{"left", contact(pose.contact_left)}, {"right", contact(pose.contact_right)}}}};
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

nlohmann::json motionToJson(const Motion& motion) {
  nlohmann::json joints = nlohmann::json::array();
  for (const char* name : kJointNames) joints.push_back(name);
  nlohmann::json bones = nlohmann::json::array();
  for (const Bone& b : kBones) bones.push_back({kJointNames[b.parent], kJointNames[b.child]});

  nlohmann::json events = nlohmann::json::array();
  for (const MotionEvent& e : motion.events)
    events.push_back({{"frame", e.frame}, {"move", e.move}, {"type", e.type}, {"phase", e.phase}});

  nlohmann::json frames = nlohmann::json::array();
  for (const MotionFrame& f : motion.frames) {
    nlohmann::json body = nlohmann::json::array();
    for (const glm::dvec3& p : f.body) body.push_back(point(p));
    const glm::dquat& q = f.lion_head.rotation;
    frames.push_back(
        {{"time", rounded(f.time, 1e9)},
         {"head", dancerToJson(f.head)},
         {"tail", dancerToJson(f.tail)},
         {"lion_head",
          {{"position", point(f.lion_head.position)},
           {"rotation", {rounded(q.x, 1e7), rounded(q.y, 1e7), rounded(q.z, 1e7), rounded(q.w, 1e7)}}}},
         {"body", std::move(body)}});
  }
  return {{"format", kFormat},
          {"scene", motion.scene},
          {"fps", motion.fps},
          {"frame_count", motion.frames.size()},
          {"duration", motion.frames.empty() ? 0.0 : rounded(motion.frames.back().time, 1e9)},
          {"joints", std::move(joints)},
          {"bones", std::move(bones)},
          {"events", std::move(events)},
          {"frames", std::move(frames)}};
}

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

std::string motionToText(const Motion& motion) {
  // One frame per line: the file stays readable and diffs stay small.
  nlohmann::json doc = motionToJson(motion);
  std::string text = "{\n";
  for (const char* key : {"format", "scene", "fps", "frame_count", "duration", "joints", "bones", "events"})
    text += "  \"" + std::string(key) + "\": " + doc[key].dump() + ",\n";
  text += "  \"frames\": [";
  const nlohmann::json& frames = doc["frames"];
  for (std::size_t i = 0; i < frames.size(); ++i) text += (i ? ",\n    " : "\n    ") + frames[i].dump();
  text += frames.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return text;
}

void saveMotion(const std::string& path, const Motion& motion) {
  writeFileAtomically(path, motionToText(motion));
}

}  // namespace liondance
