// kanegen-export: prints, as JSON, everything the code generator (generator/kanegen_gen) needs to
// know about a model. The generator never parses the YAML schema itself: the model goes through the
// runtime's own loader and build_multibody, so the two can never disagree on what a file means.
//
// Usage: kanegen-export MODEL.yaml [--scenario NAME]   (JSON on stdout; exit 1 on a model error)
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "kanegen/engine/body_inertia.hpp"
#include "kanegen/engine/multibody.hpp"
#include "kanegen/engine/zero_pattern.hpp"
#include "kanegen/model/loader.hpp"

namespace {

using namespace kanegen;

// Shortest text that reads back as the same double (17 significant digits always do).
std::string num(double x) {
  if (x == 0.0) return std::signbit(x) ? "-0.0" : "0.0";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string str(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string vec(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

std::string mat3(const Mat3& R) {
  std::string o = "[";
  for (int i = 0; i < 3; ++i) o += (i ? ", " : "") + vec(R.row(i).transpose());
  return o + "]";
}

// Which entries of a 3 x M shape matrix are exactly zero (structure the generator may bake in).
std::string mask(const Matrix3X& A) {
  std::string o = "[";
  for (int i = 0; i < 3; ++i) {
    o += i ? ", [" : "[";
    for (int r = 0; r < A.cols(); ++r) o += std::string(r ? ", " : "") + (A(i, r) != 0.0 ? "1" : "0");
    o += "]";
  }
  return o + "]";
}
// The runtime's layout of the invariant pattern, block by block (the generator checks each block).
std::string layout(int n_modes) {
  std::string o = "[";
  for (const InvariantBlock& b : invariant_layout(n_modes))
    o += std::string(o.size() > 1 ? ", " : "") + "{\"name\": " + str(b.name) + ", \"rows\": " + std::to_string(b.rows) +
         ", \"cols\": " + std::to_string(b.cols) + ", \"offset\": " + std::to_string(b.offset) + "}";
  return o + "]";
}

const char* kind_name(SpeedKind k) {
  switch (k) {
    case SpeedKind::Rotation: return "rotation";
    case SpeedKind::Translation: return "translation";
    case SpeedKind::Modal: return "modal";
  }
  return "?";
}

template <class D>
std::string dof(const D& a, int index) {
  std::ostringstream o;
  o << "{\"index\": " << index << ", \"name\": " << str(a.name) << ", \"axis\": " << a.axis << ", \"mode\": \""
    << to_string(a.mode) << "\", \"locked_value\": " << num(a.locked_value) << ", \"coord\": " << a.coord
    << ", \"speed\": " << a.speed << "}";
  return o.str();
}

void print(const Model& m, const MultibodyModel& mb, std::ostream& out) {
  out << "{\n";
  out << "  \"format\": 1,\n";
  out << "  \"name\": " << str(mb.name) << ",\n";
  out << "  \"content_hash\": " << str(m.content_hash) << ",\n";
  out << "  \"gravity\": " << vec(mb.gravity) << ",\n";
  out << "  \"gravity_zero\": " << (mb.gravity.isZero(0.0) ? "true" : "false") << ",\n";
  out << "  \"options\": {\"geometric_stiffening\": " << (m.options.geometric_stiffening ? "true" : "false")
      << ", \"membrane\": \"" << (m.options.membrane == MembraneEnergy::Full
                                                   ? "full"
                                                   : m.options.membrane == MembraneEnergy::Cubic ? "cubic" : "condensed") << "\"},\n";
  out << "  \"nq\": " << mb.nq << ", \"nu\": " << mb.nu << ", \"ny\": " << mb.ny << ", \"np\": " << mb.np << ",\n";
  out << "  \"bodies\": [\n";
  for (size_t i = 0; i < mb.bodies.size(); ++i) {
    const BodyModel& b = mb.bodies[i];
    out << "    {\"number\": " << i + 1 << ", \"name\": " << str(b.name) << ", \"parent\": " << b.parent
        << ", \"flexible\": " << (b.flexible ? "true" : "false") << ", \"n_modes\": " << b.n_modes
        << ", \"modal_coord\": " << b.modal_coord << ", \"modal_speed\": " << b.modal_speed << ",\n";
    out << "     \"families\": [";
    for (int r = 0; r < b.n_modes; ++r) out << (r ? ", " : "") << str(to_string(b.modal->modes[r].family));
    out << "],\n";
    out << "     \"quaternion\": " << (b.quaternion ? "true" : "false") << ", \"quat_coord\": " << b.quat_coord
        << ", \"quat_speed\": " << b.quat_speed << ",\n";
    out << "     \"angles\": [";
    for (size_t j = 0; j < b.angles.size(); ++j) out << (j ? ", " : "") << dof(b.angles[j], static_cast<int>(j));
    out << "],\n     \"translations\": [";
    for (size_t j = 0; j < b.translations.size(); ++j)
      out << (j ? ", " : "") << dof(b.translations[j], static_cast<int>(j));
    out << "],\n";
    out << "     \"joint_position\": " << vec(b.joint_position) << ", \"joint_on_beam\": "
        << (b.joint_on_beam ? "true" : "false") << ", \"joint_arc_length\": " << num(b.joint_arc_length) << ",\n";
    if (b.joint_on_beam)
      out << "     \"joint_shape_mask\": {\"phi\": " << mask(b.joint_shape.phi) << ", \"psi\": " << mask(b.joint_shape.psi)
          << "},\n";
    out << "     \"R_PJ\": " << mat3(b.R_PJ) << ",\n";
    out << "     \"invariant_pattern\": " << str(invariant_pattern(*b.invariants)) << ",\n";
    out << "     \"invariant_layout\": " << layout(b.invariants->M) << ",\n";
    if (b.modal) {
      out << "     \"K_pattern\": " << str(zero_pattern(b.modal->K)) << ", \"G_axial_patterns\": [";
      for (size_t j = 0; j < b.modal->G_axial.size(); ++j)
        out << (j ? ", " : "") << str(zero_pattern(b.modal->G_axial[j]));
      out << "],\n";
    }
    // All-zero damping (modal_damping: 0) is none: the generated code leaves the loop out.
    const bool damped = b.modal && b.modal->damping.size() == b.n_modes && b.modal->damping.cwiseAbs().maxCoeff() > 0.0;
    out << "     \"n_membrane_elements\": " << (b.modal ? b.modal->membrane.size() : 0) << ", \"has_damping\": "
        << (damped ? "true" : "false") << "}" << (i + 1 < mb.bodies.size() ? "," : "") << "\n";
  }
  out << "  ],\n  \"speeds\": [\n";
  for (int j = 0; j < mb.nu; ++j) {
    const SpeedInfo& s = mb.speeds[j];
    out << "    {\"index\": " << j << ", \"name\": " << str(s.name) << ", \"kind\": \"" << kind_name(s.kind)
        << "\", \"body\": " << s.body << ", \"prescribed\": " << (s.prescribed ? "true" : "false")
        << ", \"index_in_set\": " << s.index_in_set << "}" << (j + 1 < mb.nu ? "," : "") << "\n";
  }
  out << "  ],\n  \"coordinates\": [";
  for (int i = 0; i < mb.nq; ++i) out << (i ? ", " : "") << str(mb.coord_names[i]);
  out << "],\n  \"loads\": [";
  for (size_t i = 0; i < mb.loads.size(); ++i) {
    const auto& l = mb.loads[i];
    out << (i ? ", " : "") << "\n    {\"body\": " << l.body << ", \"kind\": \""
        << (l.kind == LoadKind::Force ? "force" : "torque") << "\", \"frame\": \""
        << (l.frame == LoadFrame::World ? "world" : "body") << "\", \"point\": " << vec(l.point)
        << ", \"value\": " << vec(l.value) << ", \"has_profile\": " << (l.profile ? "true" : "false") << "}";
  }
  out << "],\n  \"sensors\": [";
  for (size_t i = 0; i < mb.sensors.size(); ++i) {
    const auto& s = mb.sensors[i];
    out << (i ? ", " : "") << "\n    {\"name\": " << str(s.name) << ", \"kind\": \""
        << (s.kind == SensorKind::Deflection ? "deflection" : "position") << "\", \"body\": " << s.body
        << ", \"point\": " << vec(s.point) << "}";
  }
  out << "]\n}\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string path, scenario;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scenario" && i + 1 < argc) {
      scenario = argv[++i];
    } else if (a == "-h" || a == "--help") {
      std::cout << "usage: kanegen-export MODEL.yaml [--scenario NAME]\n";
      return 0;
    } else if (path.empty()) {
      path = a;
    } else {
      std::cerr << "kanegen-export: unexpected argument '" << a << "'\n";
      return 2;
    }
  }
  if (path.empty()) {
    std::cerr << "usage: kanegen-export MODEL.yaml [--scenario NAME]\n";
    return 2;
  }
  try {
    Model m = load_model(path);
    if (!scenario.empty()) m = with_scenario(m, scenario);
    const MultibodyModel mb = build_multibody(m);
    print(m, mb, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "kanegen-export: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
