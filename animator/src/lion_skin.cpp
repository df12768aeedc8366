// The lion's skinned meshes: the cloth tube along the body curve with its
// fringe, the trousers and the shoes (lion_skin.h).

#include "liondance/animator/lion_skin.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include "body_dimensions.h"
#include "curves.h"

namespace liondance {

LionSkinDimensions LionSkinDimensions::scaled(double k) const {
  LionSkinDimensions d = *this;
  for (double* v :
       {&d.cloth_half_width, &d.cloth_arch_height, &d.cloth_depth, &d.cloth_front_depth, &d.cloth_rise,
        &d.fringe_length, &d.trouser_hip_radius, &d.trouser_knee_radius, &d.trouser_cuff_radius,
        &d.shoe_half_width, &d.shoe_heel, &d.shoe_toe, &d.shoe_top, &d.shoe_sole})
    *v *= k;
  return d;
}

std::array<float, 4> lionMaterialColor(LionMaterial material) {
  switch (material) {
    case LionMaterial::kCloth:
    case LionMaterial::kTrousers:
      return {0.80f, 0.45f, 0.04f, 1.0f};  // the shipped lion_body.glb's colour
    case LionMaterial::kFringe:
      return {0.85f, 0.82f, 0.75f, 1.0f};  // white fur, as the head's trim
    case LionMaterial::kShoes:
      return {0.03f, 0.03f, 0.03f, 1.0f};
  }
  return {1.0f, 1.0f, 1.0f, 1.0f};
}

const char* lionMaterialName(LionMaterial material) {
  switch (material) {
    case LionMaterial::kCloth:
      return "lion_body.cloth";
    case LionMaterial::kFringe:
      return "lion_body.fringe";
    case LionMaterial::kTrousers:
      return "lion_legs.trousers";
    case LionMaterial::kShoes:
      return "lion_legs.shoes";
  }
  return "";
}

bool lionMaterialDoubleSided(LionMaterial material) { return material != LionMaterial::kShoes; }

bool isCoveredLegBone(const Bone& bone) {
  return bone.child == kLeftKnee || bone.child == kLeftAnkle || bone.child == kLeftToe ||
         bone.child == kRightKnee || bone.child == kRightAnkle || bone.child == kRightToe;
}

namespace {

using Influence = std::vector<std::pair<int, double>>;

/// Clamped uniform B-spline of degree `p` over `n` control points: the knots.
std::vector<double> clampedKnots(int n, int p) {
  std::vector<double> t;
  const int spans = n - p;
  for (int i = 0; i <= p; ++i) t.push_back(0.0);
  for (int i = 1; i < spans; ++i) t.push_back(static_cast<double>(i) / spans);
  for (int i = 0; i <= p; ++i) t.push_back(1.0);
  return t;
}

/// The nonzero basis functions at u (Cox-de Boor), as (control point, weight).
Influence bsplineWeights(const std::vector<double>& t, int n, int p, double u) {
  u = std::clamp(u, 0.0, 1.0);
  int span = p;
  while (span < n - 1 && u >= t[static_cast<std::size_t>(span + 1)]) ++span;
  std::vector<double> N(static_cast<std::size_t>(p + 1), 0.0), left(N.size()), right(N.size());
  N[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[static_cast<std::size_t>(j)] = u - t[static_cast<std::size_t>(span + 1 - j)];
    right[static_cast<std::size_t>(j)] = t[static_cast<std::size_t>(span + j)] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double denom = right[static_cast<std::size_t>(r + 1)] + left[static_cast<std::size_t>(j - r)];
      const double temp = denom > 0.0 ? N[static_cast<std::size_t>(r)] / denom : 0.0;
      N[static_cast<std::size_t>(r)] = saved + right[static_cast<std::size_t>(r + 1)] * temp;
      saved = left[static_cast<std::size_t>(j - r)] * temp;
    }
    N[static_cast<std::size_t>(j)] = saved;
  }
  Influence out;
  for (int j = 0; j <= p; ++j)
    if (N[static_cast<std::size_t>(j)] > 1e-9) out.push_back({span - p + j, N[static_cast<std::size_t>(j)]});
  return out;
}

/// Up to four influences, normalised in float; unused slots are joint 0 with
/// weight 0, as the glTF validator wants.
void bind(SkinnedMesh& m, Influence influence) {
  std::sort(influence.begin(), influence.end(),
            [](const auto& a, const auto& b) { return a.second > b.second; });
  if (influence.size() > 4) influence.resize(4);
  double sum = 0.0;
  for (const auto& w : influence) sum += w.second;
  std::array<std::uint16_t, 4> joints{};
  std::array<float, 4> weights{};
  float total = 0.0f;
  for (std::size_t i = 0; i < influence.size(); ++i) {
    joints[i] = static_cast<std::uint16_t>(influence[i].first);
    weights[i] = i + 1 < influence.size() ? static_cast<float>(influence[i].second / sum) : 1.0f - total;
    total += weights[i];
  }
  m.joints.push_back(joints);
  m.weights.push_back(weights);
}

void addVertex(SkinnedMesh& m, const glm::dvec3& p, const glm::dvec3& n, const Influence& influence) {
  m.positions.emplace_back(p);
  m.normals.emplace_back(glm::normalize(n));
  bind(m, influence);
}

/// Two triangles a-b-c, a-c-d: a, b, c, d go counter-clockwise seen from
/// the side the normals point to (glTF's front face; Blender shades a face
/// wound against its normals dark).
void quad(SkinnedMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

glm::dvec3 safeNormalize(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double l = glm::length(v);
  return l > 1e-9 ? v / l : fallback;
}

/// Columns x, y, z and origin.
glm::dmat4 frameOf(const glm::dvec3& x, const glm::dvec3& y, const glm::dvec3& z, const glm::dvec3& origin) {
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(x, 0.0);
  m[1] = glm::dvec4(y, 0.0);
  m[2] = glm::dvec4(z, 0.0);
  m[3] = glm::dvec4(origin, 1.0);
  return m;
}

constexpr int kRingsPerSpan = 8;
constexpr int kTrouserSegments = 14;
constexpr int kShoeAround = 14, kShoeAlong = 9;

struct BodyLayout {
  int n = 0, degree = 0;
  std::vector<double> knots, greville;
};

BodyLayout bodyLayout(std::size_t points) {
  BodyLayout b;
  b.n = static_cast<int>(points);
  if (b.n < 2) return b;
  b.degree = std::min(3, b.n - 1);
  b.knots = clampedKnots(b.n, b.degree);
  for (int j = 0; j < b.n; ++j) {
    double s = 0.0;
    for (int i = 1; i <= b.degree; ++i) s += b.knots[static_cast<std::size_t>(j + i)];
    b.greville.push_back(s / b.degree);
  }
  return b;
}

/// The cloth's cross-section scale at fraction u: narrower at the back of
/// the head, and closing towards the tail.
double clothScale(const LionSkinDimensions& d, double u) {
  const double head = d.head_end_scale + (1.0 - d.head_end_scale) * smoothstep(u / 0.08);
  const double tail =
      1.0 - (1.0 - d.tail_end_scale) * smoothstep((u - d.tail_taper_from) / (1.0 - d.tail_taper_from));
  return head * tail;
}

void addCloth(LionSkin& skin, const BodyLayout& b, double length, const LionSkinDimensions& d) {
  SkinnedMesh cloth;
  cloth.name = "lion_body.cloth";
  cloth.material = LionMaterial::kCloth;
  SkinnedMesh fringe;
  fringe.name = "lion_body.fringe";
  fringe.material = LionMaterial::kFringe;

  // The cross-section, left lower edge -> ridge -> right lower edge, in the
  // ring's (x, z) with the ridge at z = rise.
  const double W = d.cloth_half_width, Ha = d.cloth_arch_height, D = d.cloth_depth;
  std::vector<glm::dvec2> profile;
  constexpr int kWall = 4, kArch = 18;
  for (int i = 0; i < kWall; ++i) {
    const double s = static_cast<double>(i) / kWall;
    profile.push_back({-W * (d.cloth_flare + (1.0 - d.cloth_flare) * s), -D + (D - Ha) * s});
  }
  for (int i = 0; i <= kArch; ++i) {
    const double phi = -kPi / 2 + kPi * i / kArch;
    profile.push_back({W * std::sin(phi), -Ha * (1.0 - std::cos(phi))});
  }
  for (int i = kWall - 1; i >= 0; --i) {
    const double s = static_cast<double>(i) / kWall;
    profile.push_back({W * (d.cloth_flare + (1.0 - d.cloth_flare) * s), -D + (D - Ha) * s});
  }
  for (glm::dvec2& p : profile) p.y += d.cloth_rise;
  const int K = static_cast<int>(profile.size());
  const int R = kRingsPerSpan * (b.n - 1) + 1;
  // Deeper over the head dancer (down to his hips) than over the tail
  // dancer (to about his knees): the walls stretch below the arch.
  auto at = [&](double u, const glm::dvec2& q) {
    const double s = clothScale(d, u);
    double z = q.y - d.cloth_rise;
    if (z < -Ha) {
      const double front = 1.0 - smoothstep((u - d.deep_until) / (d.shallow_from - d.deep_until));
      const double depth = D + (d.cloth_front_depth - D) * front;
      z = -Ha + (z + Ha) * (depth - Ha) / (D - Ha);
    }
    return glm::dvec3(q.x * s, -u * length, d.cloth_rise + z * s);
  };
  auto weights = [&](double u) { return bsplineWeights(b.knots, b.n, b.degree, u); };
  for (int r = 0; r < R; ++r) {
    const double u = static_cast<double>(r) / (R - 1);
    const double du = 0.5 / (R - 1);
    const Influence w = weights(u);
    for (int k = 0; k < K; ++k) {
      const glm::dvec2& q = profile[static_cast<std::size_t>(k)];
      const glm::dvec2& qa = profile[static_cast<std::size_t>(std::max(k - 1, 0))];
      const glm::dvec2& qb = profile[static_cast<std::size_t>(std::min(k + 1, K - 1))];
      const glm::dvec3 along = at(std::min(u + du, 1.0), q) - at(std::max(u - du, 0.0), q);
      const glm::dvec3 across = at(u, qb) - at(u, qa);
      addVertex(cloth, at(u, q), glm::cross(along, across), w);
    }
  }
  for (int r = 0; r + 1 < R; ++r)
    for (int k = 0; k + 1 < K; ++k) {
      const auto i = static_cast<std::uint32_t>(r * K + k);
      quad(cloth, i, i + static_cast<std::uint32_t>(K), i + 1 + static_cast<std::uint32_t>(K), i + 1);
    }
  // Closes the tail's tip.
  {
    const auto tip = static_cast<std::uint32_t>(cloth.positions.size());
    addVertex(cloth,
              glm::dvec3(0.0, -length - 0.3 * d.fringe_length, d.cloth_rise - 0.25 * D * d.tail_end_scale),
              {0.0, -1.0, 0.0}, weights(1.0));
    const auto last = static_cast<std::uint32_t>((R - 1) * K);
    for (int k = 0; k + 1 < K; ++k)
      cloth.indices.insert(cloth.indices.end(), {last + static_cast<std::uint32_t>(k), tip,
                                                 last + static_cast<std::uint32_t>(k + 1)});
  }

  // The fringe: teeth hanging from both lower edges, two per ring interval,
  // starting a little above the edge so that no gap shows.
  const int T = 2 * (R - 1);
  for (int side = 0; side < 2; ++side) {
    const glm::dvec2 edge = side == 0 ? profile.front() : profile.back();
    const glm::dvec2 above = side == 0 ? profile[1] : profile[static_cast<std::size_t>(K - 2)];
    const glm::dvec2 up = glm::normalize(above - edge);
    const glm::dvec2 top = edge + up * 0.02;
    const glm::dvec3 normal(side == 0 ? -(D - Ha) : (D - Ha), 0.0, (d.cloth_flare - 1.0) * W);
    const auto base = static_cast<std::uint32_t>(fringe.positions.size());
    for (int m = 0; m <= T; ++m) {
      const double u = static_cast<double>(m) / T;
      addVertex(fringe, at(u, top), normal, weights(u));
    }
    for (int m = 0; m < T; ++m) {
      const double u = (m + 0.5) / T;
      const double s = clothScale(d, u);
      const double hang = d.fringe_length * (m % 2 == 0 ? 1.0 : 0.7);
      glm::dvec3 p = at(u, edge);
      p.z -= hang * s;
      addVertex(fringe, p, normal, weights(u));
    }
    for (int m = 0; m < T; ++m) {
      const std::uint32_t a = base + static_cast<std::uint32_t>(m),
                          tip = base + static_cast<std::uint32_t>(T + 1 + m);
      if (side == 0)
        fringe.indices.insert(fringe.indices.end(), {a, tip, a + 1});
      else
        fringe.indices.insert(fringe.indices.end(), {a, a + 1, tip});
    }
  }
  skin.meshes.push_back(std::move(cloth));
  skin.meshes.push_back(std::move(fringe));
}

/// A trouser leg from the hip (rest at `hip`, down -z) over the knee to a
/// cuff at the ankle, bound to the thigh and shin joints.
void addTrousers(LionSkin& skin, const std::string& name, const glm::dvec3& hip, double thigh, double shin,
                 int thigh_joint, const LionSkinDimensions& d) {
  SkinnedMesh m;
  m.name = name;
  m.material = LionMaterial::kTrousers;
  const double rh = d.trouser_hip_radius, rk = d.trouser_knee_radius, rc = d.trouser_cuff_radius;
  // (z from the hip, radius): a dome over the hip, then down to the cuff.
  std::vector<glm::dvec2> profile;
  for (int i = 1; i <= 3; ++i) {
    const double a = kPi / 2 * i / 3.0;
    profile.push_back({0.6 * rh * std::cos(a), rh * std::sin(a)});
  }
  const double blend = 0.08 * (thigh + shin) / 2.0;
  const double knee = -thigh;
  for (const glm::dvec2& p :
       {glm::dvec2(-0.3 * thigh, rh), glm::dvec2(-0.65 * thigh, 0.5 * (rh + rk) + 0.005),
        glm::dvec2(knee + blend, rk), glm::dvec2(knee, rk), glm::dvec2(knee - blend, rk),
        glm::dvec2(knee - 0.4 * shin, 0.5 * (rk + rc)), glm::dvec2(knee - 0.8 * shin, rc * 0.95),
        glm::dvec2(knee - shin + 0.02, rc)})
    profile.push_back(p);
  const auto first = static_cast<std::uint32_t>(m.positions.size());
  // Apex.
  addVertex(m, hip + glm::dvec3(0.0, 0.0, 0.6 * rh), {0.0, 0.0, 1.0}, {{thigh_joint, 1.0}});
  const int P = static_cast<int>(profile.size());
  for (int i = 0; i < P; ++i) {
    const glm::dvec2 q = profile[static_cast<std::size_t>(i)];
    const glm::dvec2 qa = i == 0 ? glm::dvec2(0.6 * rh, 0.0) : profile[static_cast<std::size_t>(i - 1)];
    const glm::dvec2 qb = profile[static_cast<std::size_t>(std::min(i + 1, P - 1))];
    const double dz = qb.x - qa.x, dr = qb.y - qa.y;
    const double s = std::clamp((q.x - (knee - blend)) / (2.0 * blend), 0.0, 1.0);  // 0 shin .. 1 thigh
    Influence w;
    if (s > 0.0) w.push_back({thigh_joint, s});
    if (s < 1.0) w.push_back({thigh_joint + 1, 1.0 - s});
    for (int k = 0; k < kTrouserSegments; ++k) {
      const double a = 2.0 * kPi * k / kTrouserSegments;
      const glm::dvec3 radial(std::cos(a), std::sin(a), 0.0);
      addVertex(m, hip + radial * q.y + glm::dvec3(0.0, 0.0, q.x),
                glm::dvec3(-dz * radial.x, -dz * radial.y, dr), w);
    }
  }
  for (int k = 0; k < kTrouserSegments; ++k) {
    const auto a = first + 1 + static_cast<std::uint32_t>(k);
    const auto b = first + 1 + static_cast<std::uint32_t>((k + 1) % kTrouserSegments);
    m.indices.insert(m.indices.end(), {first, a, b});
  }
  for (int i = 0; i + 1 < P; ++i)
    for (int k = 0; k < kTrouserSegments; ++k) {
      const auto row = first + 1 + static_cast<std::uint32_t>(i * kTrouserSegments);
      const auto a = row + static_cast<std::uint32_t>(k);
      const auto b = row + static_cast<std::uint32_t>((k + 1) % kTrouserSegments);
      quad(m, a, a + kTrouserSegments, b + kTrouserSegments, b);
    }
  skin.meshes.push_back(std::move(m));
}

/// A soft shoe around the foot joint (rest at `ankle`, y forward, z up): a
/// half ellipsoid over a flatter sole.
void addShoe(LionSkin& skin, const std::string& name, const glm::dvec3& ankle, double foot, int joint,
             const LionSkinDimensions& d) {
  SkinnedMesh m;
  m.name = name;
  m.material = LionMaterial::kShoes;
  const double y0 = -d.shoe_heel, y1 = foot + d.shoe_toe;
  const double cy = 0.5 * (y0 + y1), ay = 0.5 * (y1 - y0), ax = d.shoe_half_width;
  const double cz = -d.shoe_sole + 0.02 * (d.shoe_sole / 0.066);
  const double up = d.shoe_top - cz, down = cz + d.shoe_sole;
  const Influence w{{joint, 1.0}};
  // Rows from the heel's end to the toe's, each a ring around the foot's axis.
  for (int i = 0; i <= kShoeAlong; ++i) {
    const double t = -kPi / 2 + kPi * i / kShoeAlong;  // along y
    const double cy_t = std::sin(t), r = std::cos(t);
    for (int k = 0; k < kShoeAround; ++k) {
      const double a = 2.0 * kPi * k / kShoeAround;
      const double sx = std::cos(a) * r, sz = std::sin(a) * r;
      const double hz = sz >= 0.0 ? up : down;
      const glm::dvec3 p(ax * sx, cy + ay * cy_t, cz + hz * sz);
      const glm::dvec3 n(sx / ax, cy_t / ay, sz / hz);
      addVertex(m, ankle + p, (i == 0 || i == kShoeAlong) ? glm::dvec3(0.0, cy_t, 0.0) : n, w);
    }
  }
  for (int i = 0; i < kShoeAlong; ++i)
    for (int k = 0; k < kShoeAround; ++k) {
      const auto a = static_cast<std::uint32_t>(i * kShoeAround + k);
      const auto b = static_cast<std::uint32_t>(i * kShoeAround + (k + 1) % kShoeAround);
      quad(m, a, a + kShoeAround, b + kShoeAround, b);
    }
  skin.meshes.push_back(std::move(m));
}

const char* const kDancers[2] = {"head", "tail"};
const char* const kSides[2] = {"l", "r"};

double horizontalLength(const glm::dvec3& v) { return std::hypot(v.x, v.y); }

}  // namespace

double lionScale(double leg_length) { return leg_length / kReferenceLegLength; }

LionSkin lionSkin(const MotionFrame& reference, double k, const LionSkinDimensions& dimensions) {
  const LionSkinDimensions d = dimensions.scaled(k);
  LionSkin skin;
  const BodyLayout b = bodyLayout(reference.body.size());
  // The rest body's length: any will do (the B-spline weights reproduce the
  // joints' spacing), so a fixed one keeps every frame's bind pose the same.
  const double length = 2.2 * k;
  for (int j = 0; j < b.n; ++j) {
    skin.joints.push_back("lion_body." + std::to_string(j));
    skin.bind.push_back(glm::translate(
        glm::dmat4(1.0), glm::dvec3(0.0, -b.greville[static_cast<std::size_t>(j)] * length, 0.0)));
  }
  if (b.n >= 2) {
    addCloth(skin, b, length, d);
  } else {
    for (LionMaterial material : {LionMaterial::kCloth, LionMaterial::kFringe}) {
      SkinnedMesh empty;
      empty.name = lionMaterialName(material);
      empty.material = material;
      skin.meshes.push_back(empty);
    }
  }
  for (int dancer = 0; dancer < 2; ++dancer) {
    const DancerPose& pose = dancer == 0 ? reference.head : reference.tail;
    for (int side = 0; side < 2; ++side) {
      const Joint hip = side == 0 ? kLeftHip : kRightHip, knee = side == 0 ? kLeftKnee : kRightKnee;
      const Joint ankle = side == 0 ? kLeftAnkle : kRightAnkle, toe = side == 0 ? kLeftToe : kRightToe;
      const double thigh = glm::length(pose.joints[knee] - pose.joints[hip]);
      const double shin = glm::length(pose.joints[ankle] - pose.joints[knee]);
      const double foot = horizontalLength(pose.joints[toe] - pose.joints[ankle]);
      // Rest legs stand apart under the rest body, straight down.
      const glm::dvec3 rest_hip((side == 0 ? -0.15 : 0.15) * k, -(0.2 + 0.9 * dancer) * length, -0.4 * k);
      const std::string prefix = std::string(kDancers[dancer]) + "." + kSides[side];
      const int thigh_joint = static_cast<int>(skin.joints.size());
      skin.joints.push_back(prefix + "_thigh");
      skin.bind.push_back(glm::translate(glm::dmat4(1.0), rest_hip));
      skin.joints.push_back(prefix + "_shin");
      skin.bind.push_back(glm::translate(glm::dmat4(1.0), rest_hip - glm::dvec3(0.0, 0.0, thigh)));
      skin.joints.push_back(prefix + "_foot");
      const glm::dvec3 rest_ankle = rest_hip - glm::dvec3(0.0, 0.0, thigh + shin);
      skin.bind.push_back(glm::translate(glm::dmat4(1.0), rest_ankle));
      addTrousers(skin, prefix + "_trousers", rest_hip, thigh, shin, thigh_joint, d);
      addShoe(skin, prefix + "_shoe", rest_ankle, foot, thigh_joint + 2, d);
    }
  }
  return skin;
}

std::vector<glm::dmat4> lionJointTransforms(const LionSkin& skin, const MotionFrame& f) {
  std::vector<glm::dmat4> out;
  out.reserve(skin.joints.size());
  const BodyLayout b = bodyLayout(f.body.size());
  for (int j = 0; j < b.n; ++j) {
    const auto at = [&](int i) { return f.body[static_cast<std::size_t>(std::clamp(i, 0, b.n - 1))]; };
    // The cloth hangs: each cross-section is upright (z up), square to the
    // lion's right, so that cross-sections never fold into each other where
    // the body curve bends down the tail dancer's back.
    // The lion's right is square to the curve's level direction there
    // (neighbouring spans weigh less), or the head's right where the curve
    // runs straight up and down.
    glm::dvec3 ahead(0.0);
    for (int i = j - 2; i <= j + 1; ++i) {
      if (i < 0 || i + 1 >= b.n) continue;
      const double w = 1.0 / (1.0 + std::abs(i + 0.5 - j));
      ahead += w * (at(i) - at(i + 1));
    }
    ahead.z = 0.0;
    const glm::dvec3 head_right = f.lion_head.rotation * glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 side = glm::length(ahead) > 1e-3
                                ? glm::normalize(glm::cross(ahead, kUp))
                                : safeNormalize(glm::dvec3(head_right.x, head_right.y, 0.0), {1.0, 0.0, 0.0});
    out.push_back(frameOf(side, glm::cross(kUp, side), kUp, at(j)));
  }
  for (int dancer = 0; dancer < 2; ++dancer) {
    const DancerPose& pose = dancer == 0 ? f.head : f.tail;
    const glm::dvec3 side = safeNormalize(pose.joints[kRightHip] - pose.joints[kLeftHip], {1.0, 0.0, 0.0});
    for (int s = 0; s < 2; ++s) {
      const Joint hip = s == 0 ? kLeftHip : kRightHip, knee = s == 0 ? kLeftKnee : kRightKnee;
      const Joint ankle = s == 0 ? kLeftAnkle : kRightAnkle, toe = s == 0 ? kLeftToe : kRightToe;
      auto limb = [&](const glm::dvec3& from, const glm::dvec3& to) {
        const glm::dvec3 z = safeNormalize(from - to, kUp);
        const glm::dvec3 x = safeNormalize(side - glm::dot(side, z) * z, {1.0, 0.0, 0.0});
        return frameOf(x, glm::cross(z, x), z, from);
      };
      out.push_back(limb(pose.joints[hip], pose.joints[knee]));
      out.push_back(limb(pose.joints[knee], pose.joints[ankle]));
      glm::dvec3 ahead = pose.joints[toe] - pose.joints[ankle];
      ahead.z = 0.0;
      const glm::dvec3 y = safeNormalize(ahead, glm::cross(kUp, side));
      out.push_back(frameOf(glm::cross(y, kUp), y, kUp, pose.joints[ankle]));
    }
  }
  out.resize(skin.joints.size(), glm::dmat4(1.0));
  return out;
}

std::vector<PosedMesh> poseLionSkin(const LionSkin& skin, const std::vector<glm::dmat4>& joints) {
  std::vector<glm::dmat4> m(skin.joints.size());
  for (std::size_t j = 0; j < m.size(); ++j) m[j] = joints.at(j) * glm::inverse(skin.bind[j]);
  std::vector<PosedMesh> out(skin.meshes.size());
  for (std::size_t i = 0; i < skin.meshes.size(); ++i) {
    const SkinnedMesh& mesh = skin.meshes[i];
    PosedMesh& posed = out[i];
    posed.positions.resize(mesh.positions.size());
    posed.normals.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      glm::dvec3 p(0.0), n(0.0);
      const glm::dvec4 rest(glm::dvec3(mesh.positions[v]), 1.0);
      const glm::dvec3 rest_n(mesh.normals[v]);
      for (int k = 0; k < 4; ++k) {
        const double w = mesh.weights[v][static_cast<std::size_t>(k)];
        if (w == 0.0) continue;
        const glm::dmat4& mj = m[mesh.joints[v][static_cast<std::size_t>(k)]];
        p += w * glm::dvec3(mj * rest);
        n += w * (glm::dmat3(mj) * rest_n);
      }
      posed.positions[v] = glm::vec3(p);
      posed.normals[v] = glm::vec3(safeNormalize(n, rest_n));
    }
    // The cloth bends more than its joints turn (each cross-section only
    // turns about z): its normals come from the posed triangles, averaged by
    // area, on the side the skinned normals point to.
    if (mesh.material != LionMaterial::kCloth) continue;
    std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
      const glm::dvec3 pa(posed.positions[a]), pb(posed.positions[b]), pc(posed.positions[c]);
      const glm::dvec3 face = glm::cross(pb - pa, pc - pa);
      sum[a] += face;
      sum[b] += face;
      sum[c] += face;
    }
    for (std::size_t v = 0; v < sum.size(); ++v) {
      const glm::dvec3 skinned(posed.normals[v]);
      glm::dvec3 n = safeNormalize(sum[v], skinned);
      if (glm::dot(n, skinned) < 0.0) n = -n;
      posed.normals[v] = glm::vec3(n);
    }
  }
  return out;
}

}  // namespace liondance
