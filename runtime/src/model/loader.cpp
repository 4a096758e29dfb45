// Model files -> kanegen::Model. The format is documented key by key in models/README.md; keep the
// two in step. Parsing is strict: unknown keys, wrong types and non-physical values are errors,
// never silently ignored, and every error names file:line:column and the key path.
#include "kanegen/model/loader.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <new>
#include <set>
#include <sstream>

#include "kanegen/model/sha256.hpp"
#include "yaml_reader.hpp"

namespace kanegen {

namespace {

using detail::did_you_mean;
using detail::index_path;
using detail::join_names;
using detail::key_path;
using detail::quote;
using detail::YamlReader;

// Largest number of finite elements per segment: far beyond any useful discretisation, small
// enough that element and mode counts cannot overflow downstream.
constexpr long long kMaxElementsPerSegment = 100000;

const std::vector<std::string> kTopKeys = {"name",     "gravity", "options", "bodies",   "joints",
                                           "profiles", "loads",   "sensors", "scenarios"};
const std::vector<std::string> kRigidKeys = {"name", "type", "mass", "com", "inertia", "points"};
const std::vector<std::string> kBeamKeys = {"name",   "type",   "mass_model",       "modal_damping", "segments",
                                            "modes",  "points", "attachment_modes", "axial_dynamics"};
const std::vector<std::string> kSegmentKeys = {"length", "E", "G", "rho", "A", "I2", "I3", "J", "k2", "k3", "elements"};
const std::vector<std::string> kModeKeys = {"axial", "torsion", "bending_12", "bending_13"};
const std::vector<std::string> kJointKeys = {"name", "parent", "child", "at", "orientation", "rotation_order",
                                             "r1",   "r2",     "r3",    "t1", "t2",          "t3"};
const std::vector<std::string> kLoadKeys = {"name", "type", "body", "at", "frame", "value", "profile"};
const std::vector<std::string> kSensorKeys = {"name", "type", "body", "at"};
const std::vector<std::string> kScenarioKeys = {"t_end", "output_dt", "geometric_stiffening", "integrator", "rtol",
                                                "atol",  "profiles"};
const std::vector<std::string> kProfileTypes = {"constant", "smooth_ramp", "spin_up", "polynomial", "sine"};

std::string stem_of(const std::string& path) {
  std::string base = path.substr(path.find_last_of("/\\") == std::string::npos ? 0 : path.find_last_of("/\\") + 1);
  const auto dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base = base.substr(0, dot);
  // The default name must be a valid identifier like an explicit `name:`.
  for (char& c : base)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) c = '_';
  if (base.empty()) return "model";
  if (std::isdigit(static_cast<unsigned char>(base[0]))) base = "_" + base;
  return base;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// Joint plus the places its topology errors point at.
struct JointRecord {
  Joint joint;
  int child = -1;   // file index of the child body
  int parent = -1;  // file index of the parent body, -1 for ground
  YAML::Node parent_node, child_node;
  std::string path;
};

class Loader {
 public:
  explicit Loader(const std::string& file) : r_(file) {}

  Model load(const std::string& text) {
    m_.file = r_.file();
    m_.content_hash = sha256_hex(text);
    const YAML::Node root = YAML::Load(text);
    if (root.IsNull() || !root.IsDefined())
      throw ModelError(SourceLocation{r_.file(), 0, 0, ""}, "the model file is empty",
                       "a map with keys " + join_names(kTopKeys));
    r_.expect_map(root, "", "a map with keys " + join_names(kTopKeys) + " at the top level");
    r_.check_keys(root, "", kTopKeys, "the model (top level)");

    m_.name = YamlReader::has(root, "name") ? r_.identifier(root["name"], "name") : stem_of(r_.file());
    if (YamlReader::has(root, "gravity")) m_.gravity = r_.vec3(root["gravity"], "gravity");
    if (YamlReader::has(root, "options")) read_options(root["options"]);
    if (YamlReader::has(root, "profiles")) read_profiles(root["profiles"]);
    read_bodies(r_.required(root, "", "bodies", "a list of bodies"));
    if (YamlReader::has(root, "joints")) {
      read_joints(root["joints"]);
    } else {
      r_.required(root, "", "joints", "a list of joints (every body hangs from one)");
    }
    order_bodies();
    if (YamlReader::has(root, "loads")) read_loads(root["loads"]);
    collect_attachment_points();
    if (YamlReader::has(root, "sensors")) read_sensors(root["sensors"]);
    if (YamlReader::has(root, "scenarios")) read_scenarios(root["scenarios"]);
    warn_unstiffened_beams();
    return std::move(m_);
  }

 private:
  YamlReader r_;
  Model m_;
  std::vector<Body> bodies_;  // file order
  std::map<std::string, int> body_index_;
  std::vector<JointRecord> joints_;  // file order
  // Bending beams without axial modes, file order; collected by the (const) body reader.
  mutable std::vector<SourceLocation> unstiffened_;

  [[noreturn]] void fail(const YAML::Node& n, const std::string& path, const std::string& problem,
                         const std::string& expected) const {
    r_.fail(n, path, problem, expected);
  }

  std::string choice(const YAML::Node& n, const std::string& path, const std::vector<std::string>& options,
                     const std::string& what) const {
    const std::string s = r_.scalar(n, path, join_names(options));
    if (std::find(options.begin(), options.end(), s) == options.end())
      fail(n, path, "unknown " + what + " " + quote(s) + did_you_mean(s, options), join_names(options));
    return s;
  }

  // --- options, profiles ---------------------------------------------------------------------
  void read_options(const YAML::Node& n) {
    r_.expect_map(n, "options", "a map of options");
    r_.check_keys(n, "options", {"geometric_stiffening", "membrane"}, "options");
    if (YamlReader::has(n, "geometric_stiffening"))
      m_.options.geometric_stiffening = r_.boolean(n["geometric_stiffening"], "options.geometric_stiffening");
    if (YamlReader::has(n, "membrane"))
    {
      const std::string e = choice(n["membrane"], "options.membrane", {"condensed", "full", "cubic"}, "membrane energy");
      m_.options.membrane = e == "cubic" ? MembraneEnergy::Cubic : e == "full" ? MembraneEnergy::Full : MembraneEnergy::Condensed;
    }
  }

  Profile read_profile(const YAML::Node& n, const std::string& path, const std::string& name) const {
    r_.expect_map(n, path, "a profile: a map with a 'type' (" + join_names(kProfileTypes) + ") and its parameters");
    Profile p;
    p.name = name;
    p.where = r_.where(n, path);
    const std::string type = choice(r_.required(n, path, "type", join_names(kProfileTypes)), key_path(path, "type"),
                                    kProfileTypes, "profile type");
    auto num = [&](const char* key, double& out) {
      if (YamlReader::has(n, key)) out = r_.number(n[key], key_path(path, key));
    };
    auto req = [&](const char* key, const std::string& expected) {
      return r_.number(r_.required(n, path, key, expected), key_path(path, key));
    };
    auto duration = [&]() {
      return r_.positive(r_.required(n, path, "duration", "a duration T > 0 in s"), key_path(path, "duration"));
    };
    if (type == "constant") {
      r_.check_keys(n, path, {"type", "value"}, "a constant profile");
      p.type = ProfileType::Constant;
      p.value = req("value", "the constant value");
    } else if (type == "smooth_ramp") {
      r_.check_keys(n, path, {"type", "from", "to", "duration", "t0"}, "a smooth_ramp profile");
      p.type = ProfileType::SmoothRamp;
      p.q0 = req("from", "the start value");
      p.q1 = req("to", "the end value");
      p.duration = duration();
      num("t0", p.t0);
    } else if (type == "spin_up") {
      r_.check_keys(n, path, {"type", "rate", "duration", "q0", "t0"}, "a spin_up profile");
      p.type = ProfileType::SpinUp;
      p.rate = req("rate", "the final rate (rad/s or m/s)");
      p.duration = duration();
      num("q0", p.q0);
      num("t0", p.t0);
    } else if (type == "polynomial") {
      r_.check_keys(n, path, {"type", "coefficients", "t0"}, "a polynomial profile");
      p.type = ProfileType::Polynomial;
      const YAML::Node c = r_.required(n, path, "coefficients", "a list of coefficients [c0, c1, ...]");
      p.coefficients = r_.numbers(c, key_path(path, "coefficients"));
      if (p.coefficients.empty())
        fail(c, key_path(path, "coefficients"), "the list is empty", "at least one coefficient [c0, c1, ...]");
      num("t0", p.t0);
    } else {
      r_.check_keys(n, path, {"type", "amplitude", "omega", "phase", "offset", "t0"}, "a sine profile");
      p.type = ProfileType::Sine;
      p.amplitude = req("amplitude", "the amplitude");
      p.omega = req("omega", "the circular frequency in rad/s");
      num("phase", p.phase);
      num("offset", p.offset);
      num("t0", p.t0);
    }
    return p;
  }

  void read_profiles(const YAML::Node& n) {
    r_.expect_map(n, "profiles", "a map from profile names to profiles");
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string name = r_.identifier(it->first, "profiles");
      const std::string path = key_path("profiles", name);
      if (!seen.insert(name).second)
        fail(it->first, path, "duplicate profile name '" + name + "'", "each profile name once");
      m_.profiles[name] = read_profile(it->second, path, name);
    }
  }

  // A reference to a profile by name.
  std::string profile_ref(const YAML::Node& n, const std::string& path) const {
    const std::string name = r_.scalar(n, path, "the name of a profile");
    if (!m_.profiles.count(name)) {
      std::vector<std::string> names;
      for (const auto& kv : m_.profiles) names.push_back(kv.first);
      fail(n, path, "unknown profile " + quote(name) + did_you_mean(name, names),
           names.empty() ? std::string("a profile defined under 'profiles' (there are none)")
                         : "a profile defined under 'profiles': " + join_names(names));
    }
    return name;
  }

  // --- bodies --------------------------------------------------------------------------------
  void read_bodies(const YAML::Node& n) {
    r_.expect_sequence(n, "bodies", "a list of bodies");
    if (n.size() == 0) fail(n, "bodies", "the list of bodies is empty", "at least one body");
    for (std::size_t i = 0; i < n.size(); ++i) {
      Body b = read_body(n[i], index_path("bodies", i), static_cast<int>(i));
      if (body_index_.count(b.name))
        fail(n[i]["name"], index_path("bodies", i) + ".name", "duplicate body name '" + b.name + "'",
             "a name not used by another body (bodies[" + std::to_string(body_index_[b.name]) + "] has it)");
      body_index_[b.name] = static_cast<int>(i);
      bodies_.push_back(std::move(b));
    }
  }

  Mat3 read_inertia(const YAML::Node& n, const std::string& path) const {
    const char* expected = "[Ixx, Iyy, Izz], [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] or a 3x3 list of rows, in kg m^2";
    r_.expect_sequence(n, path, expected);
    Mat3 I = Mat3::Zero();
    const bool rows = n.size() == 3 && n[0].IsSequence();
    if (rows) {
      for (std::size_t i = 0; i < 3; ++i) {
        const std::string rp = index_path(path, i);
        const Vec3 row = r_.vec3(n[i], rp);
        I.row(static_cast<int>(i)) = row.transpose();
      }
      const double scale = I.cwiseAbs().maxCoeff();
      for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
          if (std::abs(I(i, j) - I(j, i)) > 1e-12 * scale)
            fail(n, path,
                 "inertia matrix is not symmetric: entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                     ") = " + fmt(I(i, j)) + " but (" + std::to_string(j + 1) + "," + std::to_string(i + 1) +
                     ") = " + fmt(I(j, i)),
                 "a symmetric matrix");
    } else if (n.size() == 3 || n.size() == 6) {
      const std::vector<double> v = r_.numbers(n, path);
      I.diagonal() << v[0], v[1], v[2];
      if (v.size() == 6) {
        I(0, 1) = I(1, 0) = v[3];
        I(0, 2) = I(2, 0) = v[4];
        I(1, 2) = I(2, 1) = v[5];
      }
    } else {
      fail(n, path, "wrong list length: got " + std::to_string(n.size()) + " entries", expected);
    }
    // Principal moments: all > 0, and each at most the sum of the other two (a real mass
    // distribution); the tolerance admits the rounding of decimal input for thin rods and plates.
    Eigen::SelfAdjointEigenSolver<Mat3> es(I, Eigen::EigenvaluesOnly);
    const Vec3 lam = es.eigenvalues();
    const std::string moments = "principal moments " + fmt(lam[0]) + ", " + fmt(lam[1]) + ", " + fmt(lam[2]);
    if (!(lam[0] > 0.0))
      fail(n, path, "inertia matrix is not positive definite (" + moments + ")",
           "a symmetric positive definite inertia matrix about the centre of mass");
    if (lam[0] + lam[1] < lam[2] * (1.0 - 1e-9))
      fail(n, path,
           "inertia violates the triangle inequality (" + moments + ": the largest exceeds the sum of the others)",
           "principal moments with I_a + I_b >= I_c for every ordering");
    return I;
  }

  BeamSegment read_segment(const YAML::Node& n, const std::string& path) const {
    r_.expect_map(n, path, "a beam segment: a map with keys " + join_names(kSegmentKeys));
    r_.check_keys(n, path, kSegmentKeys, "a beam segment");
    BeamSegment s;
    s.where = r_.where(n, path);
    auto pos = [&](const char* key, const char* expected) {
      return r_.positive(r_.required(n, path, key, expected), key_path(path, key));
    };
    s.length = pos("length", "the segment length in m (> 0)");
    s.E = pos("E", "Young's modulus in N/m^2 (> 0)");
    s.rho = pos("rho", "the density in kg/m^3 (> 0)");
    s.A = pos("A", "the cross-section area in m^2 (> 0)");
    s.I2 = pos("I2", "the second moment of area about n2 in m^4 (> 0)");
    s.I3 = pos("I3", "the second moment of area about n3 in m^4 (> 0)");
    s.J = YamlReader::has(n, "J") ? r_.positive(n["J"], key_path(path, "J")) : s.I2 + s.I3;
    if (YamlReader::has(n, "k2")) s.k2 = r_.non_negative(n["k2"], key_path(path, "k2"));
    if (YamlReader::has(n, "k3")) s.k3 = r_.non_negative(n["k3"], key_path(path, "k3"));
    if (YamlReader::has(n, "G")) {
      s.G = r_.positive(n["G"], key_path(path, "G"));
    } else if (s.k2 > 0.0 || s.k3 > 0.0) {
      fail(n, key_path(path, "G"), "missing key 'G': shear deformation (k2 or k3 > 0) needs the shear modulus",
           "G: the shear modulus in N/m^2 (> 0), or k2 = k3 = 0");
    }
    const YAML::Node e = r_.required(n, path, "elements", "the number of finite elements (>= 1)");
    s.elements = static_cast<int>(r_.integer(e, key_path(path, "elements"), 1, kMaxElementsPerSegment));
    return s;
  }

  double beam_arc_length(const Body& b, const YAML::Node& n, const std::string& path) const {
    const double L = b.beam_length();
    const std::string range = "an arc length s with 0 <= s <= " + fmt(L) + " (the length of beam '" + b.name + "')";
    if (YamlReader::looks_numeric(n)) {
      const double s = r_.number(n, path);
      // Summing segment lengths rounds; an s at the tip written as the decimal sum must pass.
      if (s < 0.0 || s > L * (1.0 + 1e-12))
        fail(n, path, "arc length " + fmt(s) + " is outside beam '" + b.name + "'", range);
      return std::min(s, L);
    }
    const std::string name = r_.scalar(n, path, range + ", 'root', 'tip' or a point name of the beam");
    if (name == "tip") return L;
    if (name == "root") return 0.0;
    std::vector<std::string> names = {"root", "tip"};
    for (const auto& p : b.points) {
      if (p.name == name) return p.position.x();
      names.push_back(p.name);
    }
    fail(n, path, "beam '" + b.name + "' has no point " + quote(name) + did_you_mean(name, names),
         range + " or one of " + join_names(names));
  }

  // A point of a rigid body (or of the ground when b is null): coordinates or a point name.
  Vec3 rigid_point(const Body* b, const YAML::Node& n, const std::string& path) const {
    if (n.IsSequence()) return r_.vec3(n, path);
    const std::string owner = b ? "body '" + b->name + "'" : std::string("the ground");
    const std::string expected = "a point [x, y, z] in m" + std::string(b ? " or the name of a point of " + owner
                                                                          : " (the ground has no named points)");
    if (!n.IsScalar() || YamlReader::looks_numeric(n)) fail(n, path, "got " + YamlReader::describe(n), expected);
    const std::string name = n.Scalar();
    std::vector<std::string> names;
    if (b)
      for (const auto& p : b->points) {
        if (p.name == name) return p.position;
        names.push_back(p.name);
      }
    fail(n, path, owner + " has no point " + quote(name) + did_you_mean(name, names), expected);
  }

  void read_points(Body& b, const YAML::Node& n, const std::string& path) const {
    r_.expect_map(n, path,
                  b.is_beam() ? "a map from point names to arc lengths" : "a map from point names to [x, y, z]");
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string name = r_.identifier(it->first, path);
      const std::string pp = key_path(path, name);
      if (!seen.insert(name).second)
        fail(it->first, pp, "duplicate point name '" + name + "'", "each point name once in the body");
      if (b.is_beam() && (name == "tip" || name == "root"))
        fail(it->first, pp,
             "point name '" + name + "' is reserved on a beam (it means s = " +
                 (name == "tip" ? std::string("length") : std::string("0")) + ")",
             "another point name");
      NamedPoint p;
      p.name = name;
      p.where = r_.where(it->second, pp);
      if (b.is_beam()) {
        if (!YamlReader::looks_numeric(it->second))
          fail(it->second, pp, "got " + YamlReader::describe(it->second), "an arc length in m");
        p.position = Vec3(beam_arc_length(b, it->second, pp), 0.0, 0.0);
      } else {
        p.position = r_.vec3(it->second, pp);
      }
      b.points.push_back(p);
    }
  }

  Body read_body(const YAML::Node& n, const std::string& path, int index) const {
    r_.expect_map(n, path, "a body: a map with keys 'name', 'type' (rigid or beam) and its parameters");
    Body b;
    b.file_index = index;
    b.where = r_.where(n, path);
    b.name = r_.identifier(r_.required(n, path, "name", "the body's name"), key_path(path, "name"));
    if (b.name == "ground")
      fail(n["name"], key_path(path, "name"), "'ground' is reserved for the inertial frame", "another body name");
    const std::string type = choice(r_.required(n, path, "type", "'rigid' or 'beam'"), key_path(path, "type"),
                                    {"rigid", "beam"}, "body type");
    if (type == "rigid") {
      b.kind = BodyKind::Rigid;
      r_.check_keys(n, path, kRigidKeys, "a rigid body",
                    {{"segments", "a beam body"},
                     {"modes", "a beam body"},
                     {"mass_model", "a beam body"},
                     {"modal_damping", "a beam body"},
                     {"attachment_modes", "a beam body"},
                     {"axial_dynamics", "a beam body"}});
      b.mass = r_.positive(r_.required(n, path, "mass", "the mass in kg (> 0)"), key_path(path, "mass"));
      if (YamlReader::has(n, "com")) b.com = r_.vec3(n["com"], key_path(path, "com"));
      b.inertia = read_inertia(r_.required(n, path, "inertia", "the inertia about the centre of mass in kg m^2"),
                               key_path(path, "inertia"));
      if (YamlReader::has(n, "points")) read_points(b, n["points"], key_path(path, "points"));
      return b;
    }
    b.kind = BodyKind::Beam;
    r_.check_keys(n, path, kBeamKeys, "a beam body",
                  {{"mass", "a rigid body (a beam's mass follows from rho and A of its segments)"},
                   {"com", "a rigid body"},
                   {"inertia", "a rigid body (a beam's inertia follows from its segments)"}});
    if (YamlReader::has(n, "mass_model"))
      b.mass_model =
          choice(n["mass_model"], key_path(path, "mass_model"), {"lumped", "consistent"}, "mass model") == "lumped"
              ? BeamMassModel::Lumped
              : BeamMassModel::Consistent;
    if (YamlReader::has(n, "modal_damping"))
      b.modal_damping = r_.non_negative(n["modal_damping"], key_path(path, "modal_damping"));
    if (YamlReader::has(n, "attachment_modes")) {
      const std::string a = choice(n["attachment_modes"], key_path(path, "attachment_modes"),
                                   {"none", "children", "children_and_loads"}, "attachment-mode set");
      b.attachment_modes = a == "none"       ? AttachmentModes::None
                           : a == "children" ? AttachmentModes::Children
                                             : AttachmentModes::ChildrenAndLoads;
    }

    const std::string sp = key_path(path, "segments");
    const YAML::Node segs = r_.required(n, path, "segments", "a list of beam segments");
    r_.expect_sequence(segs, sp, "a list of beam segments");
    if (segs.size() == 0) fail(segs, sp, "the list of segments is empty", "at least one segment");
    long long total_elements = 0;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      b.segments.push_back(read_segment(segs[i], index_path(sp, i)));
      total_elements += b.segments.back().elements;
    }

    if (YamlReader::has(n, "modes")) {
      const std::string mp = key_path(path, "modes");
      const YAML::Node modes = n["modes"];
      r_.expect_map(modes, mp, "a map with mode counts " + join_names(kModeKeys));
      r_.check_keys(modes, mp, kModeKeys, "the mode counts");
      // Clamped root: every node but the root is free. Axial and torsion have one DOF per free
      // node, each bending family two (displacement and rotation).
      const std::string te = std::to_string(total_elements);
      auto count = [&](const char* key, long long per_element, const char* what) {
        if (!YamlReader::has(modes, key)) return 0;
        const std::string kp = key_path(mp, key);
        const long long c = r_.integer(modes[key], kp, 0, 1000000000LL);
        const long long max = per_element * total_elements;
        if (c > max)
          fail(modes[key], kp,
               std::to_string(c) + " " + what + " modes requested but the beam's " + te + " elements have only " +
                   std::to_string(max) + " " + what + " degrees of freedom",
               "at most " + std::to_string(max) + " " + what + " modes, or more elements");
        return static_cast<int>(c);
      };
      b.modes.axial = count("axial", 1, "axial");
      b.modes.torsion = count("torsion", 1, "torsion");
      b.modes.bending12 = count("bending_12", 2, "bending_12");
      b.modes.bending13 = count("bending_13", 2, "bending_13");
      if (b.modes.torsion > 0)
        for (std::size_t i = 0; i < b.segments.size(); ++i)
          if (!YamlReader::has(segs[i], "G"))
            fail(segs[i], index_path(sp, i) + ".G", "missing key 'G': the beam has torsion modes",
                 "G: the shear modulus in N/m^2 (> 0), or torsion: 0");
    }
    read_axial_dynamics(b, n, path);
    if (YamlReader::has(n, "points")) read_points(b, n["points"], key_path(path, "points"));
    return b;
  }

  // After the mode counts: quasi-static axial coordinates need axial modes to follow. A beam that
  // bends without axial modes is remembered for the stiffening warning (warn_unstiffened_beams()).
  void read_axial_dynamics(Body& b, const YAML::Node& n, const std::string& path) const {
    if (YamlReader::has(n, "axial_dynamics")) {
      const std::string kp = key_path(path, "axial_dynamics");
      const std::string v = choice(n["axial_dynamics"], kp, {"dynamic", "quasi_static"}, "axial dynamics");
      b.axial_dynamics = v == "quasi_static" ? AxialDynamics::QuasiStatic : AxialDynamics::Dynamic;
      if (b.axial_dynamics == AxialDynamics::QuasiStatic && b.modes.axial == 0)
        fail(n["axial_dynamics"], kp, "quasi_static axial dynamics on a beam that keeps no axial modes",
             "modes: {axial: 1 or more} with quasi_static, or axial_dynamics: dynamic");
    }
    if (b.modes.axial == 0 && b.modes.bending12 + b.modes.bending13 > 0) {
      const bool has_modes = YamlReader::has(n, "modes");
      const bool has_axial = has_modes && n["modes"].IsMap() && YamlReader::has(n["modes"], "axial");
      unstiffened_.push_back(r_.where(has_axial ? n["modes"]["axial"] : has_modes ? n["modes"] : n,
                                      key_path(path, has_axial ? "modes.axial" : "modes")));
    }
  }

  // Geometric stiffening is carried by the kept axial modes (the membrane energy's axial force), so a
  // bending beam with none is silently unstiffened wherever stiffening is on: say so.
  void warn_unstiffened_beams() {
    bool stiffening = m_.options.geometric_stiffening;
    for (const Scenario& sc : m_.scenarios) stiffening = stiffening || sc.geometric_stiffening.value_or(false);
    if (!stiffening) return;
    for (const SourceLocation& w : unstiffened_)
      m_.warnings.push_back(w.str() + ": the beam keeps bending modes but no axial mode, so it gets no geometric "
                                      "stiffening (the axial force is carried by the kept axial modes); keep "
                                      "modes: {axial: 1 or more}, or set geometric_stiffening: false to say so");
  }

  // --- joints --------------------------------------------------------------------------------
  Mat3 read_orientation(const YAML::Node& n, const std::string& path) const {
    const char* expected = "{axis: [x, y, z], angle: radians} or a 3x3 rotation matrix given as a list of rows";
    if (n.IsMap()) {
      r_.check_keys(n, path, {"axis", "angle"}, "an orientation");
      const YAML::Node axis_node = r_.required(n, path, "axis", "the rotation axis [x, y, z]");
      const Vec3 axis = r_.vec3(axis_node, key_path(path, "axis"));
      const double angle =
          r_.number(r_.required(n, path, "angle", "the rotation angle in rad"), key_path(path, "angle"));
      if (!(axis.norm() > 0.0))
        fail(axis_node, key_path(path, "axis"), "the axis is the zero vector", "a nonzero axis");
      return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    }
    if (!n.IsSequence() || n.size() != 3) fail(n, path, "got " + YamlReader::describe(n), expected);
    Mat3 R;
    for (std::size_t i = 0; i < 3; ++i) R.row(static_cast<int>(i)) = r_.vec3(n[i], index_path(path, i)).transpose();
    // Decimal input of 10 significant digits passes; anything further off is a wrong matrix.
    const double err = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
    if (err > 1e-9)
      fail(n, path, "the orientation matrix is not orthonormal (max |R^T R - I| = " + fmt(err) + ")",
           "a rotation matrix: orthonormal rows, determinant +1");
    if (R.determinant() < 0.0)
      fail(n, path, "the orientation matrix has determinant -1 (a reflection, not a rotation)",
           "a rotation matrix: orthonormal rows, determinant +1");
    return R;
  }

  DofSpec read_dof(const YAML::Node& n, const std::string& path) const {
    const char* expected =
        "free, locked, {mode: free, initial: q0, rate: qd0}, {mode: locked, value: q} or "
        "{mode: prescribed, profile: NAME}";
    DofSpec d;
    d.where = r_.where(n, path);
    const std::vector<std::string> modes = {"free", "locked", "prescribed"};
    if (n.IsScalar()) {
      const std::string s = choice(n, path, modes, "DOF mode");
      if (s == "prescribed") fail(n, path, "a prescribed DOF needs a profile", "{mode: prescribed, profile: NAME}");
      d.mode = s == "free" ? DofMode::Free : DofMode::Locked;
      return d;
    }
    if (!n.IsMap()) fail(n, path, "got " + YamlReader::describe(n), expected);
    const std::string mode =
        choice(r_.required(n, path, "mode", join_names(modes)), key_path(path, "mode"), modes, "DOF mode");
    if (mode == "free") {
      r_.check_keys(n, path, {"mode", "initial", "rate"}, "a free DOF",
                    {{"value", "a locked DOF"}, {"profile", "a prescribed DOF"}});
      d.mode = DofMode::Free;
      if (YamlReader::has(n, "initial")) d.initial = r_.number(n["initial"], key_path(path, "initial"));
      if (YamlReader::has(n, "rate")) d.initial_rate = r_.number(n["rate"], key_path(path, "rate"));
    } else if (mode == "locked") {
      r_.check_keys(n, path, {"mode", "value"}, "a locked DOF",
                    {{"initial", "a free DOF"}, {"rate", "a free DOF"}, {"profile", "a prescribed DOF"}});
      d.mode = DofMode::Locked;
      if (YamlReader::has(n, "value")) d.initial = r_.number(n["value"], key_path(path, "value"));
    } else {
      r_.check_keys(n, path, {"mode", "profile"}, "a prescribed DOF",
                    {{"initial", "a free DOF (a prescribed DOF starts where its profile starts)"},
                     {"rate", "a free DOF"},
                     {"value", "a locked DOF"}});
      d.mode = DofMode::Prescribed;
      if (!YamlReader::has(n, "profile"))
        fail(n, key_path(path, "profile"), "a prescribed DOF needs a profile",
             "profile: NAME (a profile under 'profiles')");
      d.profile = profile_ref(n["profile"], key_path(path, "profile"));
    }
    return d;
  }

  std::string body_ref_problem(const std::string& name, bool allow_ground) const {
    std::vector<std::string> names;
    if (allow_ground) names.push_back("ground");
    for (const auto& b : bodies_) names.push_back(b.name);
    return "unknown body " + quote(name) + did_you_mean(name, names);
  }

  std::string body_names() const {
    std::vector<std::string> names;
    for (const auto& b : bodies_) names.push_back(b.name);
    return join_names(names);
  }

  void read_joints(const YAML::Node& n) {
    r_.expect_sequence(n, "joints", "a list of joints");
    std::map<std::string, std::size_t> names;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string path = index_path("joints", i);
      const YAML::Node j = n[i];
      r_.expect_map(j, path, "a joint: a map with keys 'name', 'parent', 'child', ...");
      r_.check_keys(j, path, kJointKeys, "a joint");
      JointRecord rec;
      rec.path = path;
      Joint& jt = rec.joint;
      jt.where = r_.where(j, path);
      jt.name = r_.identifier(r_.required(j, path, "name", "the joint's name"), key_path(path, "name"));
      if (names.count(jt.name))
        fail(j["name"], key_path(path, "name"), "duplicate joint name '" + jt.name + "'",
             "a name not used by another joint (joints[" + std::to_string(names[jt.name]) + "] has it)");
      names[jt.name] = i;

      rec.parent_node = r_.required(j, path, "parent", "a body name or 'ground'");
      jt.parent = r_.scalar(rec.parent_node, key_path(path, "parent"), "a body name or 'ground'");
      if (jt.parent != "ground") {
        const auto it = body_index_.find(jt.parent);
        if (it == body_index_.end())
          fail(rec.parent_node, key_path(path, "parent"), body_ref_problem(jt.parent, true) + " as joint parent",
               "'ground' or one of the bodies: " + body_names());
        rec.parent = it->second;
      }
      rec.child_node = r_.required(j, path, "child", "a body name");
      jt.child = r_.scalar(rec.child_node, key_path(path, "child"), "a body name");
      {
        const auto it = body_index_.find(jt.child);
        if (it == body_index_.end())
          fail(rec.child_node, key_path(path, "child"),
               jt.child == "ground" ? std::string("the ground cannot be a joint's child")
                                    : body_ref_problem(jt.child, false) + " as joint child",
               "one of the bodies: " + body_names());
        rec.child = it->second;
      }

      const Body* parent = rec.parent >= 0 ? &bodies_[static_cast<std::size_t>(rec.parent)] : nullptr;
      const std::string ap = key_path(path, "at");
      if (parent && parent->is_beam()) {
        jt.on_beam = true;
        const YAML::Node at = r_.required(
            j, path, "at", "the arc length s on beam '" + parent->name + "' (a number, 'tip' or a point name)");
        jt.arc_length = beam_arc_length(*parent, at, ap);
        jt.position = Vec3(jt.arc_length, 0.0, 0.0);
      } else if (YamlReader::has(j, "at")) {
        jt.position = rigid_point(parent, j["at"], ap);
      }
      if (YamlReader::has(j, "orientation"))
        jt.R_PJ = read_orientation(j["orientation"], key_path(path, "orientation"));
      if (YamlReader::has(j, "rotation_order")) {
        const std::string rp = key_path(path, "rotation_order");
        const YAML::Node ro = j["rotation_order"];
        const char* expected = "a permutation of [1, 2, 3], e.g. [3, 1, 2]";
        r_.expect_sequence(ro, rp, expected);
        if (ro.size() != 3) fail(ro, rp, "wrong list length: got " + std::to_string(ro.size()) + " entries", expected);
        bool used[3] = {false, false, false};
        for (std::size_t a = 0; a < 3; ++a) {
          const int axis = static_cast<int>(r_.integer(ro[a], index_path(rp, a), 1, 3));
          if (used[axis - 1])
            fail(ro, rp,
                 "rotation_order repeats axis " + std::to_string(axis) + ", so it is not a permutation of 1, 2, 3",
                 expected);
          used[axis - 1] = true;
          jt.rotation_order[a] = axis - 1;
        }
      }
      static const char* kRot[3] = {"r1", "r2", "r3"};
      static const char* kTra[3] = {"t1", "t2", "t3"};
      for (int a = 0; a < 3; ++a) {
        jt.rotation[a].where = r_.where(j, key_path(path, kRot[a]));
        jt.translation[a].where = r_.where(j, key_path(path, kTra[a]));
        if (YamlReader::has(j, kRot[a])) jt.rotation[a] = read_dof(j[kRot[a]], key_path(path, kRot[a]));
        if (YamlReader::has(j, kTra[a])) jt.translation[a] = read_dof(j[kTra[a]], key_path(path, kTra[a]));
      }
      joints_.push_back(std::move(rec));
    }
  }

  // --- topology: paper numbering -------------------------------------------------------------
  void order_bodies() {
    const std::size_t nb = bodies_.size();
    std::vector<int> joint_of(nb, -1);
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      const JointRecord& rec = joints_[j];
      const auto c = static_cast<std::size_t>(rec.child);
      if (joint_of[c] >= 0)
        fail(rec.child_node, key_path(rec.path, "child"),
             "body '" + rec.joint.child + "' is already the child of joint '" +
                 joints_[static_cast<std::size_t>(joint_of[c])].joint.name + "'",
             "each body the child of exactly one joint");
      joint_of[c] = static_cast<int>(j);
    }
    for (std::size_t b = 0; b < nb; ++b)
      if (joint_of[b] < 0)
        throw ModelError(
            SourceLocation{r_.file(), bodies_[b].where.line, bodies_[b].where.column, bodies_[b].where.key_path},
            "body '" + bodies_[b].name + "' has no joint", "a joint with child: " + bodies_[b].name);
    int root = -1;
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      if (joints_[j].parent >= 0) continue;
      if (root >= 0)
        fail(joints_[j].parent_node, key_path(joints_[j].path, "parent"),
             "a second body hangs from the ground (joint '" + joints_[j].joint.name + "'; joint '" +
                 joints_[static_cast<std::size_t>(root)].joint.name + "' already connects body '" +
                 joints_[static_cast<std::size_t>(root)].joint.child + "' to it)",
             "exactly one joint with parent: ground (body 1 of the tree)");
      root = static_cast<int>(j);
    }
    // Each body has exactly one parent, so following parents either reaches the ground or cycles.
    std::vector<int> state(nb, 0);  // 0 unseen, 1 on the current walk, 2 reaches the ground
    for (std::size_t start = 0; start < nb; ++start) {
      std::vector<int> walk;
      int b = static_cast<int>(start);
      while (b >= 0 && state[static_cast<std::size_t>(b)] == 0) {
        state[static_cast<std::size_t>(b)] = 1;
        walk.push_back(b);
        b = joints_[static_cast<std::size_t>(joint_of[static_cast<std::size_t>(b)])].parent;
      }
      if (b >= 0 && state[static_cast<std::size_t>(b)] == 1) {
        std::string cycle = bodies_[static_cast<std::size_t>(b)].name;
        const auto first = std::find(walk.begin(), walk.end(), b);
        for (auto it = first + 1; it != walk.end(); ++it) cycle += " -> " + bodies_[static_cast<std::size_t>(*it)].name;
        cycle += " -> " + bodies_[static_cast<std::size_t>(b)].name;
        const JointRecord& rec = joints_[static_cast<std::size_t>(joint_of[static_cast<std::size_t>(b)])];
        fail(rec.parent_node, key_path(rec.path, "parent"), "the joints form a cycle (child -> parent: " + cycle + ")",
             "a tree: following the parents from any body ends at 'ground'");
      }
      for (int w : walk) state[static_cast<std::size_t>(w)] = 2;
    }
    if (root < 0)  // unreachable: no root with >= 1 body implies a cycle, reported above
      throw ModelError(SourceLocation{r_.file(), 0, 0, "joints"}, "no body hangs from the ground",
                       "exactly one joint with parent: ground");

    // Depth-first preorder from body 1; children in the file order of the bodies list.
    std::vector<std::vector<int>> children(nb);
    for (const auto& rec : joints_)
      if (rec.parent >= 0) children[static_cast<std::size_t>(rec.parent)].push_back(rec.child);
    for (auto& c : children) std::sort(c.begin(), c.end());
    std::vector<int> order;
    std::vector<int> stack = {joints_[static_cast<std::size_t>(root)].child};
    while (!stack.empty()) {
      const int b = stack.back();
      stack.pop_back();
      order.push_back(b);
      const auto& c = children[static_cast<std::size_t>(b)];
      for (auto it = c.rbegin(); it != c.rend(); ++it) stack.push_back(*it);
    }
    std::vector<int> number(nb, 0);  // file index -> paper number
    for (std::size_t k = 0; k < order.size(); ++k) number[static_cast<std::size_t>(order[k])] = static_cast<int>(k) + 1;
    std::vector<int> parent(nb + 1, 0);
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto b = static_cast<std::size_t>(order[k]);
      const JointRecord& rec = joints_[static_cast<std::size_t>(joint_of[b])];
      m_.bodies.push_back(bodies_[b]);
      m_.joints.push_back(rec.joint);
      parent[k + 1] = rec.parent < 0 ? 0 : number[static_cast<std::size_t>(rec.parent)];
      if (order[k] != static_cast<int>(k)) m_.renumbered = true;
    }
    m_.tree = make_tree_array(parent);
  }

  // Where each beam's attachment modes apply their unit loads: its children's connection points,
  // and with children_and_loads its loads' points, in file order.
  void collect_attachment_points() {
    for (const Joint& j : m_.joints) {
      if (!j.on_beam) continue;
      Body& parent = m_.bodies[static_cast<std::size_t>(m_.body_number(j.parent) - 1)];
      if (parent.attachment_modes != AttachmentModes::None) parent.attachment_points.push_back(j.arc_length);
    }
    for (const Load& l : m_.loads) {
      Body& b = m_.bodies[static_cast<std::size_t>(m_.body_number(l.body) - 1)];
      if (b.is_beam() && b.attachment_modes == AttachmentModes::ChildrenAndLoads)
        b.attachment_points.push_back(l.point.x());
    }
  }

  // --- loads, sensors, scenarios -------------------------------------------------------------
  const Body& body_ref(const YAML::Node& n, const std::string& path) const {
    const std::string name = r_.scalar(n, path, "a body name");
    const int k = m_.body_number(name);
    if (k <= 0) fail(n, path, body_ref_problem(name, false), "one of the bodies: " + body_names());
    return m_.bodies[static_cast<std::size_t>(k - 1)];
  }

  void read_loads(const YAML::Node& n) {
    r_.expect_sequence(n, "loads", "a list of loads");
    std::set<std::string> names;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string path = index_path("loads", i);
      const YAML::Node l = n[i];
      r_.expect_map(l, path, "a load: a map with keys " + join_names(kLoadKeys));
      r_.check_keys(l, path, kLoadKeys, "a load");
      Load load;
      load.where = r_.where(l, path);
      load.name = r_.identifier(r_.required(l, path, "name", "the load's name"), key_path(path, "name"));
      if (!names.insert(load.name).second)
        fail(l["name"], key_path(path, "name"), "duplicate load name '" + load.name + "'",
             "a name not used by another load");
      load.kind = choice(r_.required(l, path, "type", "'force' or 'torque'"), key_path(path, "type"),
                         {"force", "torque"}, "load type") == "force"
                      ? LoadKind::Force
                      : LoadKind::Torque;
      const Body& b = body_ref(r_.required(l, path, "body", "the name of the body it acts on"), key_path(path, "body"));
      load.body = b.name;
      if (b.is_beam()) {
        const double s = YamlReader::has(l, "at") ? beam_arc_length(b, l["at"], key_path(path, "at")) : b.beam_length();
        load.point = Vec3(s, 0.0, 0.0);
      } else if (YamlReader::has(l, "at")) {
        load.point = rigid_point(&b, l["at"], key_path(path, "at"));
      }
      if (YamlReader::has(l, "frame"))
        load.frame = choice(l["frame"], key_path(path, "frame"), {"world", "body"}, "frame") == "world"
                         ? LoadFrame::World
                         : LoadFrame::Body;
      load.value =
          r_.vec3(r_.required(l, path, "value", "[x, y, z] in N (force) or N m (torque)"), key_path(path, "value"));
      if (YamlReader::has(l, "profile")) load.profile = profile_ref(l["profile"], key_path(path, "profile"));
      m_.loads.push_back(load);
    }
  }

  void read_sensors(const YAML::Node& n) {
    r_.expect_sequence(n, "sensors", "a list of sensors");
    std::set<std::string> names;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string path = index_path("sensors", i);
      const YAML::Node s = n[i];
      r_.expect_map(s, path, "a sensor: a map with keys " + join_names(kSensorKeys));
      r_.check_keys(s, path, kSensorKeys, "a sensor");
      Sensor sensor;
      sensor.where = r_.where(s, path);
      sensor.name = r_.identifier(r_.required(s, path, "name", "the sensor's name"), key_path(path, "name"));
      if (!names.insert(sensor.name).second)
        fail(s["name"], key_path(path, "name"), "duplicate sensor name '" + sensor.name + "'",
             "a name not used by another sensor (sensor names prefix the output columns)");
      sensor.kind = choice(r_.required(s, path, "type", "'deflection' or 'position'"), key_path(path, "type"),
                           {"deflection", "position"}, "sensor type") == "deflection"
                        ? SensorKind::Deflection
                        : SensorKind::Position;
      const YAML::Node body_node = r_.required(s, path, "body", "the name of the body it measures");
      const Body& b = body_ref(body_node, key_path(path, "body"));
      sensor.body = b.name;
      if (sensor.kind == SensorKind::Deflection && !b.is_beam())
        fail(body_node, key_path(path, "body"), "body '" + b.name + "' is rigid; a deflection sensor measures a beam",
             "the name of a beam body");
      if (b.is_beam()) {
        sensor.arc_length =
            YamlReader::has(s, "at") ? beam_arc_length(b, s["at"], key_path(path, "at")) : b.beam_length();
        sensor.point = Vec3(sensor.arc_length, 0.0, 0.0);
      } else if (YamlReader::has(s, "at")) {
        sensor.point = rigid_point(&b, s["at"], key_path(path, "at"));
      }
      m_.sensors.push_back(sensor);
    }
  }

  void read_scenarios(const YAML::Node& n) {
    r_.expect_map(n, "scenarios", "a map from scenario names to scenarios");
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      Scenario sc;
      sc.name = r_.identifier(it->first, "scenarios");
      const std::string path = key_path("scenarios", sc.name);
      if (!seen.insert(sc.name).second)
        fail(it->first, path, "duplicate scenario name '" + sc.name + "'", "each scenario name once");
      const YAML::Node s = it->second;
      r_.expect_map(s, path, "a scenario: a map with keys " + join_names(kScenarioKeys));
      r_.check_keys(s, path, kScenarioKeys, "a scenario");
      sc.where = r_.where(s, path);
      auto pos = [&](const char* key, std::optional<double>& out) {
        if (YamlReader::has(s, key)) out = r_.positive(s[key], key_path(path, key));
      };
      pos("t_end", sc.t_end);
      pos("output_dt", sc.output_dt);
      pos("rtol", sc.rtol);
      pos("atol", sc.atol);
      // Only when both are given: a default belongs to the run's options (scenario_options()).
      if (sc.output_dt && sc.t_end && *sc.output_dt > *sc.t_end)
        fail(s["output_dt"], key_path(path, "output_dt"),
             "output_dt " + fmt(*sc.output_dt) + " is longer than t_end " + fmt(*sc.t_end), "output_dt <= t_end");
      if (YamlReader::has(s, "geometric_stiffening"))
        sc.geometric_stiffening = r_.boolean(s["geometric_stiffening"], key_path(path, "geometric_stiffening"));
      if (YamlReader::has(s, "integrator")) {
        // The list of methods belongs to the integrate layer (integrator_names()); the model layer
        // checks only the form, so that it does not depend on the integrators.
        const std::string ip = key_path(path, "integrator");
        const char* expected = "an integrator name such as dopri5, rkf78 or cvode-bdf";
        sc.integrator = r_.scalar(s["integrator"], ip, expected);
        bool ok = !sc.integrator.empty() && sc.integrator.size() <= 64;
        for (char c : sc.integrator) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
        if (!ok) fail(s["integrator"], ip, "invalid integrator name " + quote(sc.integrator), expected);
      }
      if (YamlReader::has(s, "profiles")) {
        const std::string pp = key_path(path, "profiles");
        const YAML::Node ps = s["profiles"];
        r_.expect_map(ps, pp, "a map from names of existing profiles to new profile definitions");
        for (auto p = ps.begin(); p != ps.end(); ++p) {
          const std::string name = profile_ref(p->first, p->first.IsScalar() ? key_path(pp, p->first.Scalar()) : pp);
          if (sc.profiles.count(name))
            fail(p->first, key_path(pp, name), "duplicate profile '" + name + "'", "each profile rebound once");
          sc.profiles[name] = read_profile(p->second, key_path(pp, name), name);
        }
      }
      m_.scenarios.push_back(std::move(sc));
    }
  }
};

}  // namespace

Model load_model_from_string(const std::string& yaml_text, const std::string& file_name) {
  try {
    return Loader(file_name).load(yaml_text);
  } catch (const ModelError&) {
    throw;
  } catch (const YAML::Exception& e) {
    // Syntax errors (ParserException, DeepRecursion) and anything else yaml-cpp throws.
    SourceLocation loc{file_name, 0, 0, ""};
    if (!e.mark.is_null()) {
      loc.line = e.mark.line + 1;
      loc.column = e.mark.column + 1;
    }
    const bool syntax = dynamic_cast<const YAML::ParserException*>(&e) != nullptr;
    throw ModelError(loc, std::string(syntax ? "YAML syntax error: " : "YAML error: ") + e.msg,
                     "a valid YAML document (see models/README.md)");
  } catch (const std::bad_alloc&) {
    throw ModelError(SourceLocation{file_name, 0, 0, ""}, "out of memory while reading the model",
                     "a model file of reasonable size");
  }
}

Model load_model(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ModelError(SourceLocation{path, 0, 0, ""}, "is a directory", "a YAML model file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(SourceLocation{path, 0, 0, ""}, "cannot open the model file", "a readable YAML model file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw ModelError(SourceLocation{path, 0, 0, ""}, "cannot read the model file", "a readable YAML model file");
  return load_model_from_string(text.str(), path);
}

const Scenario& find_scenario(const Model& m, const std::string& scenario_name) {
  const Scenario* sc = m.scenario(scenario_name);
  if (!sc) {
    std::vector<std::string> names;
    for (const auto& s : m.scenarios) names.push_back(s.name);
    throw ModelError(
        SourceLocation{m.file, 0, 0, "scenarios"},
        "unknown scenario " + quote(scenario_name) + did_you_mean(scenario_name, names),
        names.empty() ? std::string("no scenario (the model defines none)") : "one of " + join_names(names));
  }
  return *sc;
}

Model with_scenario(const Model& m, const std::string& scenario_name) {
  const Scenario* sc = &find_scenario(m, scenario_name);
  Model out = m;
  for (const auto& kv : sc->profiles) out.profiles[kv.first] = kv.second;
  if (sc->geometric_stiffening) out.options.geometric_stiffening = *sc->geometric_stiffening;
  return out;
}

}  // namespace kanegen
