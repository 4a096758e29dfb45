// kanegen check MODEL: validate and describe the tree.
#include <cstdio>
#include <iostream>

#include "cli_common.hpp"
#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/multibody.hpp"

namespace kanegen::cli {

namespace {


int run_check(const std::string& path, const std::string& scenario) {
  const Model m = load(path, scenario);
  const MultibodyModel mb = build_multibody(m);  // also builds the modal data: catches mode-count errors
  std::printf("model %s (%s)\n", m.name.c_str(), m.file.c_str());
  std::printf("  sha256 %s\n", m.content_hash.c_str());
  std::printf("  gravity [%g, %g, %g] m/s^2, geometric stiffening %s, membrane energy %s\n", m.gravity.x(),
              m.gravity.y(), m.gravity.z(), m.options.geometric_stiffening ? "on" : "off",
              m.options.membrane == MembraneEnergy::Condensed ? "condensed"
              : m.options.membrane == MembraneEnergy::Full                  ? "full"
                                                                            : "cubic (paper)");
  if (m.renumbered) std::printf("  bodies renumbered into the paper's order (parents before children)\n");
  std::printf("\nbodies (%zu):\n", m.bodies.size());
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const Body& b = m.bodies[i];
    if (b.is_beam()) {
      int elements = 0;
      for (const BeamSegment& s : b.segments) elements += s.elements;
      std::printf("  %zu %-14s beam   length %g m, %zu segment(s), %d elements, %s mass, modes axial %d torsion %d "
                  "bending_12 %d bending_13 %d (file entry %d)\n",
                  i + 1, b.name.c_str(), b.beam_length(), b.segments.size(), elements,
                  b.mass_model == BeamMassModel::Lumped ? "lumped" : "consistent", b.modes.axial, b.modes.torsion,
                  b.modes.bending12, b.modes.bending13, b.file_index + 1);
      const BeamModalData& md = *mb.bodies[i].modal;
      const int* a = md.family_attachment;
      if (a[0] + a[1] + a[2] + a[3] > 0) {
        std::printf("                      + attachment modes axial %d torsion %d bending_12 %d bending_13 %d (at s =",
                    a[0], a[1], a[2], a[3]);
        for (double s : b.attachment_points) std::printf(" %g", s);
        std::printf(" m)\n");
      }
    } else {
      std::printf("  %zu %-14s rigid  mass %g kg, com [%g, %g, %g] m (file entry %d)\n", i + 1, b.name.c_str(), b.mass,
                  b.com.x(), b.com.y(), b.com.z(), b.file_index + 1);
    }
  }
  std::printf("\njoints:\n");
  const char* rot[3] = {"r1", "r2", "r3"};
  const char* tra[3] = {"t1", "t2", "t3"};
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const Joint& j = m.joints[i];
    std::printf("  %-14s %s -> %s", j.name.c_str(), j.parent.c_str(), j.child.c_str());
    if (j.on_beam)
      std::printf(" at s = %g m\n", j.arc_length);
    else
      std::printf(" at [%g, %g, %g] m\n", j.position.x(), j.position.y(), j.position.z());
    for (int a = 0; a < 3; ++a)
      for (int kind = 0; kind < 2; ++kind) {
        const DofSpec& d = kind == 0 ? j.rotation[a] : j.translation[a];
        if (d.mode == DofMode::Locked && d.initial == 0.0) continue;
        std::printf("      %s %-10s", kind == 0 ? rot[a] : tra[a], to_string(d.mode));
        if (d.mode == DofMode::Prescribed)
          std::printf(" profile %s", d.profile.c_str());
        else if (d.mode == DofMode::Free)
          std::printf(" initial %g, rate %g", d.initial, d.initial_rate);
        else
          std::printf(" at %g", d.initial);
        std::printf("\n");
      }
  }
  std::printf("\ngeneralized speeds y (%d free), prescribed %d, coordinates %d:\n", mb.ny, mb.np, mb.nq);
  for (const SpeedInfo& s : mb.speeds) std::printf("  %-28s %s\n", s.name.c_str(), s.prescribed ? "prescribed" : "free");
  std::printf("\ntree array Gamma^i(k) (paper Sec. II), H(k):\n   k ");
  const TreeArray& t = m.tree;
  for (size_t i = 0; i < t.gamma.size(); ++i) std::printf(" G^%zu", i);
  std::printf("   H\n");
  for (int k = 1; k <= t.n; ++k) {
    std::printf("  %2d ", k);
    for (size_t i = 0; i < t.gamma.size(); ++i) std::printf(" %3d", t.gamma[i][k]);
    std::printf("  %2d  %s\n", t.H[k], m.bodies[k - 1].name.c_str());
  }
  if (!m.scenarios.empty()) {
    std::printf("\nscenarios:");
    for (const Scenario& s : m.scenarios) std::printf(" %s", s.name.c_str());
    std::printf("\n");
  }
  std::printf("\nok\n");
  return kExitOk;
}

}  // namespace

void add_check(CLI::App& app, std::function<int()>& run) {
  auto* cmd = app.add_subcommand("check", "Validate a model file and print its bodies, joints, DOFs and tree array");
  auto path = std::make_shared<std::string>();
  auto scenario = std::make_shared<std::string>();
  cmd->add_option("model", *path, "Model file (YAML)")->required();
  cmd->add_option("--scenario", *scenario, "Apply this scenario first");
  cmd->callback([&run, path, scenario] { run = [path, scenario] { return run_check(*path, *scenario); }; });
}

}  // namespace kanegen::cli
