#include "core/linear/mode_deformation.h"

#include <map>

namespace flexdyn::linear {

std::vector<BodyModeDeformation> CalcModeDeformations(const Model& model, const Mode& mode,
                                                      const std::vector<std::string>& state_names) {
  std::map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(state_names.size()); ++i) index[state_names[i]] = i;
  std::vector<BodyModeDeformation> result;
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.body(b);
    if (body.num_modes == 0) continue;
    BodyModeDeformation d;
    d.body = b;
    d.body_name = body.name;
    d.xi = Eigen::VectorXcd::Zero(body.num_modes);
    bool any = false;
    for (int k = 0; k < body.num_modes; ++k) {
      auto it = index.find("body." + body.name + ".xi" + std::to_string(k + 1));
      if (it == index.end()) continue;
      d.xi(k) = mode.eigenvector(it->second);
      any = true;
    }
    if (!any) continue;
    if (body.fe_mode_shapes.size() > 0) {
      const int nodes = static_cast<int>(body.fe_node_positions_B.rows());
      d.node_positions_B = body.fe_node_positions_B;
      const Eigen::VectorXcd u = body.fe_mode_shapes.cast<std::complex<double>>() * d.xi;
      d.node_displacements = Eigen::Map<const Eigen::MatrixXcd>(u.data(), 6, nodes).transpose();
    }
    result.push_back(std::move(d));
  }
  return result;
}

}  // namespace flexdyn::linear
