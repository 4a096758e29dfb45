// A beam's natural frequencies per family: the full finite-element eigenproblem of each family and
// the attachment modes' Ritz frequencies, which exist only in the reduced basis (modal data).
#include <algorithm>

#include "kanegen/beam/modal_data.hpp"

namespace kanegen {

std::vector<FamilyFrequencies> beam_frequencies(const Body& beam) {
  const bool no_G = std::any_of(beam.segments.begin(), beam.segments.end(), [](const BeamSegment& s) { return !(s.G > 0); });
  const BeamModalData md = build_modal_data(beam);
  std::vector<FamilyFrequencies> out;
  for (ModeFamily f : {ModeFamily::Axial, ModeFamily::Torsion, ModeFamily::Bending12, ModeFamily::Bending13}) {
    FamilyFrequencies ff;
    ff.family = f;
    if (f == ModeFamily::Torsion && no_G) {
      ff.computed = false;
      out.push_back(std::move(ff));
      continue;
    }
    ff.kept = mode_count(beam.modes, f);
    ff.omega = family_matrices(beam, f).omega;
    const int fi = static_cast<int>(f);
    const int att0 = md.family_offset[fi] + md.family_count[fi] - md.family_attachment[fi];
    for (int i = 0; i < md.family_attachment[fi]; ++i) ff.attachment_omega.push_back(md.modes[att0 + i].omega);
    out.push_back(std::move(ff));
  }
  return out;
}

}  // namespace kanegen
