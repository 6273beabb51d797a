#include "app/workbench/mode_labels.h"

#include <QStringList>
#include <algorithm>

namespace flexdyn::workbench {

std::vector<ModeLabel> MakeModeLabels(const std::vector<linear::Mode>& modes,
                                      const std::vector<std::string>& state_names, double max_zeta,
                                      double min_wn_rad_s) {
  std::vector<int> picked;
  for (size_t k = 0; k < modes.size(); ++k) {
    const linear::Mode& m = modes[k];
    if (m.eigenvalue.imag() > 0.0 && m.zeta < max_zeta && m.wn_rad_s >= min_wn_rad_s)
      picked.push_back(static_cast<int>(k));
  }
  std::sort(picked.begin(), picked.end(),
            [&](int a, int b) { return modes[a].wn_rad_s < modes[b].wn_rad_s; });
  std::vector<ModeLabel> labels;
  QStringList owners;
  for (int k : picked) {
    const QString owner = QString::fromStdString(linear::DescribeModeOwner(modes[k], state_names));
    if (!labels.empty() && modes[k].wn_rad_s <= 1.02 * labels.back().wn_rad_s) {
      if (!owners.contains(owner)) {
        owners << owner;
        labels.back().text = owners.join(QStringLiteral(", "));
      }
      continue;
    }
    owners = QStringList{owner};
    labels.push_back({k, modes[k].wn_rad_s, owner});
  }
  return labels;
}

}  // namespace flexdyn::workbench
