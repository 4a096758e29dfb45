// kanegen modes MODEL: natural frequencies per beam and mode family (finite elements, and the
// analytic Euler-Bernoulli / bar solution where the beam is uniform).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli_common.hpp"
#include "kanegen/beam/modal_data.hpp"
#include "kanegen/model/errors.hpp"

namespace kanegen::cli {

namespace {

constexpr double kTwoPi = 6.283185307179586;

int run_modes(const std::string& path, const std::string& body_name, bool json, int count) {
  const Model m = load(path, "");
  bool found = body_name.empty();
  bool first_body = true;
  if (json) std::printf("{\"model\": \"%s\", \"bodies\": [", m.name.c_str());
  for (const Body& b : m.bodies) {
    if (!b.is_beam() || (!body_name.empty() && b.name != body_name)) continue;
    found = true;
    if (json)
      std::printf("%s\n  {\"body\": \"%s\", \"length\": %.17g, \"families\": {", first_body ? "" : ",", b.name.c_str(),
                  b.beam_length());
    else
      std::printf("body %s (beam, length %g m)\n", b.name.c_str(), b.beam_length());
    first_body = false;
    bool first_family = true;
    for (const FamilyFrequencies& ff : beam_frequencies(b)) {
      const ModeFamily f = ff.family;
      if (!ff.computed) {
        if (json)
          std::printf("%s\n    \"%s\": {\"kept\": 0, \"fe_rad_s\": [], \"analytic_rad_s\": []}", first_family ? "" : ",",
                      to_string(f));
        else
          std::printf("  %-10s not computed: a segment gives no shear modulus G\n", to_string(f));
        first_family = false;
        continue;
      }
      const Eigen::VectorXd& omega = ff.omega;
      const int n_kept = ff.kept;
      const int n = std::min<int>(static_cast<int>(omega.size()), std::max(count, n_kept));
      const std::vector<double> exact = analytic_frequencies(b, f, n);
      const std::vector<double>& att = ff.attachment_omega;
      const int n_att = static_cast<int>(att.size());
      if (json) {
        std::printf("%s\n    \"%s\": {\"kept\": %d, \"fe_rad_s\": [", first_family ? "" : ",", to_string(f), n_kept);
        for (int i = 0; i < n; ++i) std::printf("%s%.17g", i ? ", " : "", omega[i]);
        std::printf("], \"analytic_rad_s\": [");
        for (size_t i = 0; i < exact.size(); ++i) std::printf("%s%.17g", i ? ", " : "", exact[i]);
        std::printf("], \"attachment_rad_s\": [");
        for (int i = 0; i < n_att; ++i) std::printf("%s%.17g", i ? ", " : "", att[i]);
        std::printf("]}");
      } else {
        std::printf("  %-10s kept %d of %ld", to_string(f), n_kept, static_cast<long>(omega.size()));
        if (n_att > 0) std::printf(", and %d attachment mode%s", n_att, n_att > 1 ? "s" : "");
        std::printf("\n");
        std::printf("      n      FE rad/s        FE Hz%s\n", exact.empty() ? "" : "   analytic rad/s    FE/analytic-1");
        for (int i = 0; i < n; ++i) {
          std::printf("  %s %3d  %12.6g %12.6g", i < n_kept ? "*" : " ", i + 1, omega[i], omega[i] / kTwoPi);
          if (i < static_cast<int>(exact.size()))
            std::printf("   %12.6g   %+12.3e", exact[i], omega[i] / exact[i] - 1.0);
          std::printf("\n");
        }
        for (int i = 0; i < n_att; ++i)
          std::printf("  * a%-2d %12.6g %12.6g   (attachment mode: Ritz frequency)\n", i + 1, att[i], att[i] / kTwoPi);
      }
      first_family = false;
    }
    if (json) std::printf("}}");
  }
  if (json) std::printf("\n]}\n");
  if (!found) {
    SourceLocation w;
    w.file = path;
    w.key_path = "--body";
    throw ModelError(w, "no beam named '" + body_name + "' in the model", "the name of a body of type beam");
  }
  if (!json)
    std::printf("(* = kept in the modal model; a = attachment modes: static shapes under unit loads at the beam's\n"
                " children (attachment_modes), orthogonal to the eigenmodes; analytic: uniform beams, shear and rotary\n"
                " inertia neglected)\n");
  return kExitOk;
}

}  // namespace

void add_modes(CLI::App& app, std::function<int()>& run) {
  auto* cmd = app.add_subcommand("modes", "Natural frequencies of every beam, per mode family (rad/s and Hz)");
  auto path = std::make_shared<std::string>();
  auto body = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto count = std::make_shared<int>(4);
  cmd->add_option("model", *path, "Model file (YAML)")->required();
  cmd->add_option("--body", *body, "Only this beam");
  cmd->add_flag("--json", *json, "Print JSON");
  cmd->add_option("--count", *count, "Frequencies to list per family (at least the kept ones)")->check(CLI::PositiveNumber);
  cmd->callback([&run, path, body, json, count] {
    run = [path, body, json, count] { return run_modes(*path, *body, *json, *count); };
  });
}

}  // namespace kanegen::cli
