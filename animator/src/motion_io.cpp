// "liondance-motion/1" documents: one writer (motionToText, which saveMotion
// writes) and one strict reader (motionFromJson, which loadMotion reads).

#include "liondance/animator/motion_io.h"

#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>

#include "liondance/base/atomic_file.h"
#include "liondance/base/format_version.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/base/version.h"

namespace liondance {

namespace {

// --- writing -----------------------------------------------------------------

// Positions are written to 0.01 mm, rotations to 1e-7: far below what any
// check or picture can tell, and it keeps the file a third of the size.
double rounded(double v, double scale) {
  const double r = std::round(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // never "-0.0"
}

// The frames are most of the file: they are written directly rather than
// through a JSON tree.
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
  /// `[v0,v1,...]`, each rounded to `digits` decimals.
  void numbers(std::initializer_list<double> values, int digits) {
    out_ += '[';
    bool first = true;
    for (const double v : values) {
      if (!first) out_ += ',';
      first = false;
      number(v, digits);
    }
    out_ += ']';
  }
  void point(const glm::dvec3& p) { numbers({p.x, p.y, p.z}, 5); }
  void quaternion(const glm::dquat& q) { numbers({q.x, q.y, q.z, q.w}, 7); }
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
  /// `routine`: the 1.3 keys (the green and the leaves) are written.
  void frame(const MotionFrame& f, bool routine) {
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
    out_ += "],\"jaw\":";
    number(f.lion_head.jaw, 5);
    out_ += ",\"eyelids\":";
    number(f.lion_head.eyelids, 5);
    out_ += "},\"body\":[";
    for (std::size_t i = 0; i < f.body.size(); ++i) {
      if (i) out_ += ',';
      point(f.body[i]);
    }
    out_ += ']';
    if (routine && f.green) {
      out_ += ",\"green\":{\"position\":";
      point(f.green->position);
      out_ += ",\"rotation\":";
      quaternion(f.green->rotation);
      out_ += ",\"scale\":";
      number(f.green->scale, 5);
      out_ += f.green->on_rod ? ",\"on_rod\":true}" : ",\"on_rod\":false}";
    }
    if (routine && !f.leaves.empty()) {
      out_ += ",\"leaves\":[";
      for (std::size_t i = 0; i < f.leaves.size(); ++i) {
        if (i) out_ += ',';
        out_ += "{\"position\":";
        point(f.leaves[i].position);
        out_ += ",\"rotation\":";
        quaternion(f.leaves[i].rotation);
        out_ += '}';
      }
      out_ += ']';
    }
    out_ += '}';
  }

 private:
  std::string& out_;
};

// --- reading -----------------------------------------------------------------

/// Reads one motion document. Every object is read with an ObjectReader, so
/// a key the version does not define is refused with the nearest known key.
/// The reader knows the version it parsed (version_): a key added in a later
/// minor version is read only when version_ has it, e.g.
/// `if (FormatVersion{1, 1} <= version_) frame.x = r.number("x", ...);`, so
/// an older file that has it is refused like any unknown key.
class MotionReader {
 public:
  explicit MotionReader(const std::string& file) : file_(file) {}

  Motion read(const nlohmann::json& document) {
    if (!document.is_object()) throw InputError(file_, "", "a motion document must be a JSON object");
    ObjectReader root(document, file_, "");
    root.required("format");
    version_ =
        parseFormat(root.string("format", ""), "motion",
                    {kMotionFormat10, kMotionFormat11, kMotionFormat12, kMotionFormat13}, file_, "/format");

    Motion m;
    root.required("scene");
    m.scene = root.string("scene", "");
    if (kMotionFormat11 <= version_) {  // 1.1
      m.program = root.string("program", "");
      m.overrides = root.strings("overrides", {}, "a string (\"/pointer=value\")");
    }
    root.required("fps");
    m.fps = root.positive("fps", 0.0);
    if (kMotionFormat13 <= version_) {  // 1.3: a routine's beat and green
      root.required("tempo_bpm");
      m.tempo_bpm = root.number("tempo_bpm", 0.0, 1.0, 1000.0);
      if (const nlohmann::json* rod = root.raw("green_rod")) m.green_rod = readRod(*rod);
    }
    root.number("duration", 0.0, 0.0);
    readJoints(root.required("joints"));
    if (const nlohmann::json* bones = root.raw("bones")) readBones(*bones);

    const nlohmann::json& events = root.required("events");
    if (!events.is_array()) root.fail("events", "must be an array");
    m.events.reserve(events.size());
    for (std::size_t i = 0; i < events.size(); ++i) m.events.push_back(readEvent(events[i], i));

    const nlohmann::json& frames = root.required("frames");
    if (!frames.is_array()) root.fail("frames", "must be an array");
    const nlohmann::json& count = root.required("frame_count");
    if (!count.is_number_integer() || count.get<std::int64_t>() != static_cast<std::int64_t>(frames.size()))
      root.fail("frame_count",
                "must be an integer equal to the number of frames (" + std::to_string(frames.size()) + ")");
    m.frames.reserve(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) m.frames.push_back(readFrame(frames[i], i));
    root.finish();
    return m;
  }

 private:
  /// N finite numbers at `parent`/`child` (a key or an index); the pointers
  /// are built only for an error, as the frames hold thousands of numbers.
  template <std::size_t N, typename Child>
  std::array<double, N> numbers(const nlohmann::json& v, const std::string& parent, const Child& child,
                                const char* what) const {
    std::array<double, N> out{};
    if (v.is_array() && v.size() == N) {
      bool fine = true;
      for (std::size_t k = 0; k < N && fine; ++k) {
        const nlohmann::json& e = v[k];
        fine = e.is_number() && std::isfinite(out[k] = e.get<double>());
      }
      if (fine) return out;
    }
    const std::string pointer = childPointer(parent, child);
    if (!v.is_array() || v.size() != N) throw InputError(file_, pointer, std::string("must be ") + what);
    for (std::size_t k = 0; k < N; ++k) finiteNumberAt(v[k], file_, childPointer(pointer, k));
    return out;  // not reached: some element failed above
  }

  template <typename Child>
  glm::dvec3 point(const nlohmann::json& v, const std::string& parent, const Child& child) const {
    const auto p = numbers<3>(v, parent, child, "an array of 3 numbers [x, y, z]");
    return {p[0], p[1], p[2]};
  }

  void readJoints(const nlohmann::json& joints) const {
    if (!joints.is_array() || joints.size() != kJointCount)
      throw InputError(file_, "/joints", "must list the " + std::to_string(kJointCount) + " joint names");
    for (std::size_t i = 0; i < kJointCount; ++i)
      if (joints[i] != kJointNames[i])
        throw InputError(file_, childPointer("/joints", i),
                         std::string("must be \"") + kJointNames[i] + "\"");
  }

  void readBones(const nlohmann::json& bones) const {
    if (!bones.is_array() || bones.size() != kBones.size())
      throw InputError(file_, "/bones",
                       "must list the skeleton's " + std::to_string(kBones.size()) + " bones");
    for (std::size_t i = 0; i < kBones.size(); ++i) {
      const nlohmann::json expected =
          nlohmann::json::array({kJointNames[kBones[i].parent], kJointNames[kBones[i].child]});
      if (bones[i] != expected)
        throw InputError(file_, childPointer("/bones", i), "must be " + expected.dump());
    }
  }

  MotionEvent readEvent(const nlohmann::json& v, std::size_t index) const {
    ObjectReader r(v, file_, childPointer("/events", index));
    MotionEvent e;
    for (const char* key : {"frame", "move", "type", "phase"}) r.required(key);
    e.frame = static_cast<int>(r.integer("frame", 0, 0, INT_MAX));
    e.move = static_cast<int>(r.integer("move", 0, -1, INT_MAX));
    if (kMotionFormat13 <= version_) {  // 1.3: a routine's events, each on its beat
      e.type = r.string("type", "",
                        {"hold", "walk", "jump", "turn", "takeoff", "landing", "gesture", "green", "bite",
                         "pull", "chew", "spit"});
      r.required("beat");
      e.beat = static_cast<int>(r.integer("beat", -1, -1, INT_MAX));
      e.name = r.string("name", "");
    } else {
      e.type = r.string("type", "", {"hold", "walk", "jump", "turn"});
    }
    e.phase = static_cast<int>(r.integer("phase", 0, 0, 2));
    r.finish();
    return e;
  }

  glm::dquat quaternion(ObjectReader& r, const char* key) const {
    const auto q = numbers<4>(r.required(key), r.pointer(), std::string(key), "a quaternion [x, y, z, w]");
    return glm::dquat(q[3], q[0], q[1], q[2]);
  }

  GreenRod readRod(const nlohmann::json& v) const {
    ObjectReader r(v, file_, "/green_rod");
    GreenRod rod;
    r.required("pole");
    rod.pole = static_cast<PoleIndex>(r.integer("pole", 0, 0, INT32_MAX));
    rod.base = point(r.required("base"), r.pointer(), std::string("base"));
    rod.tip = point(r.required("tip"), r.pointer(), std::string("tip"));
    rod.hang = point(r.required("hang"), r.pointer(), std::string("hang"));
    r.finish();
    return rod;
  }

  GreenPose readGreen(const nlohmann::json& v, const std::string& pointer) const {
    ObjectReader r(v, file_, pointer);
    GreenPose g;
    g.position = point(r.required("position"), pointer, std::string("position"));
    g.rotation = quaternion(r, "rotation");
    r.required("scale");
    g.scale = r.number("scale", 1.0, 0.0, 1.0);
    r.required("on_rod");
    g.on_rod = r.boolean("on_rod", true);
    r.finish();
    return g;
  }

  std::vector<LeafPose> readLeaves(const nlohmann::json& v, const std::string& pointer) const {
    if (!v.is_array()) throw InputError(file_, pointer, "must be an array of leaves");
    std::vector<LeafPose> leaves;
    leaves.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      ObjectReader r(v[i], file_, childPointer(pointer, i));
      LeafPose leaf;
      leaf.position = point(r.required("position"), r.pointer(), std::string("position"));
      leaf.rotation = quaternion(r, "rotation");
      r.finish();
      leaves.push_back(leaf);
    }
    return leaves;
  }

  PoleIndex contact(ObjectReader& r, const char* key) const {
    const nlohmann::json& v = r.required(key);
    if (v.is_null()) return kNoPole;
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > INT32_MAX)
      r.fail(key, "must be a pole index (an integer >= 0) or null");
    return static_cast<PoleIndex>(v.get<std::int64_t>());
  }

  DancerPose readDancer(const nlohmann::json& v, const std::string& pointer) const {
    ObjectReader r(v, file_, pointer);
    DancerPose pose;
    const nlohmann::json& joints = r.required("joints");
    const std::string jp = r.pointerTo("joints");
    if (!joints.is_array() || joints.size() != kJointCount)
      throw InputError(file_, jp, "must list " + std::to_string(kJointCount) + " joint positions");
    for (std::size_t i = 0; i < kJointCount; ++i) pose.joints[i] = point(joints[i], jp, i);
    ObjectReader c(r.required("contact"), file_, r.pointerTo("contact"));
    pose.contact_left = contact(c, "left");
    pose.contact_right = contact(c, "right");
    c.finish();
    r.finish();
    return pose;
  }

  MotionFrame readFrame(const nlohmann::json& v, std::size_t index) const {
    const std::string p = childPointer("/frames", index);
    ObjectReader r(v, file_, p);
    MotionFrame frame;
    r.required("time");
    frame.time = r.number("time", 0.0);
    frame.head = readDancer(r.required("head"), r.pointerTo("head"));
    frame.tail = readDancer(r.required("tail"), r.pointerTo("tail"));

    ObjectReader lion(r.required("lion_head"), file_, r.pointerTo("lion_head"));
    frame.lion_head.position = point(lion.required("position"), lion.pointer(), std::string("position"));
    const auto q = numbers<4>(lion.required("rotation"), lion.pointer(), std::string("rotation"),
                              "a quaternion [x, y, z, w]");
    frame.lion_head.rotation = glm::dquat(q[3], q[0], q[1], q[2]);
    if (kMotionFormat12 <= version_) {  // 1.2: the expression
      lion.required("jaw");
      frame.lion_head.jaw = lion.number("jaw", 0.0, 0.0, 1.0);
      lion.required("eyelids");
      frame.lion_head.eyelids = lion.number("eyelids", 0.0, 0.0, 1.0);
    }
    lion.finish();

    const nlohmann::json& body = r.required("body");
    const std::string bp = r.pointerTo("body");
    if (!body.is_array()) throw InputError(file_, bp, "must be an array of points");
    frame.body.reserve(body.size());
    for (std::size_t k = 0; k < body.size(); ++k) frame.body.push_back(point(body[k], bp, k));
    if (kMotionFormat13 <= version_) {  // 1.3: the green and the spat leaves
      if (const nlohmann::json* green = r.raw("green")) frame.green = readGreen(*green, r.pointerTo("green"));
      if (const nlohmann::json* leaves = r.raw("leaves"))
        frame.leaves = readLeaves(*leaves, r.pointerTo("leaves"));
    }
    r.finish();
    return frame;
  }

  const std::string& file_;
  FormatVersion version_;
};

}  // namespace

Motion motionFromJson(const nlohmann::json& document, const std::string& file) {
  return MotionReader(file).read(document);
}

Motion loadMotion(const std::string& path) { return motionFromJson(readJsonFile(path), path); }

std::string motionToText(const Motion& motion) {
  // Keys in the contract's order, one frame per line: the file stays
  // readable and diffs stay small.
  std::string text = "{\n";
  const auto line = [&text](const char* key, const nlohmann::ordered_json& value) {
    text += std::string("  \"") + key + "\": " + value.dump() + ",\n";
  };
  line("format", formatString("motion", motion.tempo_bpm > 0.0 ? kMotionFormat : kMotionFormat12));
  line("scene", motion.scene);
  line("program", motion.program.empty() ? std::string("liondance ") + kVersion : motion.program);
  line("overrides", motion.overrides);
  const bool routine = motion.tempo_bpm > 0.0;
  line("fps", motion.fps);
  if (routine) line("tempo_bpm", motion.tempo_bpm);
  line("frame_count", motion.frames.size());
  line("duration", motion.frames.empty() ? 0.0 : rounded(motion.frames.back().time, 1e9));
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (const char* name : kJointNames) joints.push_back(name);
  line("joints", joints);
  nlohmann::ordered_json bones = nlohmann::ordered_json::array();
  for (const Bone& b : kBones)
    bones.push_back(nlohmann::ordered_json::array({kJointNames[b.parent], kJointNames[b.child]}));
  line("bones", bones);
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const MotionEvent& e : motion.events) {
    nlohmann::ordered_json event = nlohmann::ordered_json::object();
    event["frame"] = e.frame;
    event["move"] = e.move;
    event["type"] = e.type;
    event["phase"] = e.phase;
    if (routine) {
      event["beat"] = e.beat;
      if (!e.name.empty()) event["name"] = e.name;
    }
    events.push_back(std::move(event));
  }
  line("events", events);
  if (routine && motion.green_rod) {
    const GreenRod& rod = *motion.green_rod;
    const auto at = [](const glm::dvec3& p) {
      return nlohmann::ordered_json::array({rounded(p.x, 1e5), rounded(p.y, 1e5), rounded(p.z, 1e5)});
    };
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    j["pole"] = rod.pole;
    j["base"] = at(rod.base);
    j["tip"] = at(rod.tip);
    j["hang"] = at(rod.hang);
    line("green_rod", j);
  }

  text.reserve(text.size() + motion.frames.size() * 2000);
  text += "  \"frames\": [";
  FrameWriter writer(text);
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    text += i ? ",\n    " : "\n    ";
    writer.frame(motion.frames[i], routine);
  }
  text += motion.frames.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return text;
}

void saveMotion(const std::string& path, const Motion& motion) {
  writeFileAtomically(path, motionToText(motion));
}

}  // namespace liondance
