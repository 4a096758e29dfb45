#pragma once
// Zero patterns of numeric model data, for generated code that reads only the entries that can be
// non-zero: the generator is given the pattern (kanegen-export), the generated constructor checks
// that the model it is handed has no non-zero entry outside it.
#include <string>

#include <Eigen/Core>

namespace kanegen {

// One character per entry, column by column: '1' non-zero, '0' exactly zero.
inline std::string zero_pattern(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  std::string p;
  p.reserve(static_cast<size_t>(m.size()));
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) p += m(i, j) != 0.0 ? '1' : '0';
  return p;
}

// True if the sizes agree and every '1' of `actual` is a '1' of `allowed`.
inline bool pattern_within(const std::string& actual, const char* allowed) {
  const std::string a(allowed);
  if (actual.size() != a.size()) return false;
  for (size_t i = 0; i < actual.size(); ++i)
    if (actual[i] == '1' && a[i] != '1') return false;
  return true;
}

}  // namespace kanegen
