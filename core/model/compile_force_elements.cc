// Compile stage of the model-file section `force_elements:` (docs/model-format.md
// "force_elements"): point-to-point springs, tethers and six-axis bushings. Called from Compile()
// once the bodies are compiled.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "core/model/model.h"

namespace flexdyn {
namespace {

bool IsRotation(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         R.determinant() > 0.0;
}

// Body index of a point's body (-1 = inertial); false with an error for an unknown name.
bool PointBody(const std::map<std::string, int>& body_index, const HingePointSpec& ps,
               const std::string& field, Diagnostics* diags, int* body) {
  if (ps.body == kInertialBodyName) {
    *body = -1;
    return true;
  }
  auto it = body_index.find(ps.body);
  if (it == body_index.end()) {
    diags->Error(ps.loc, field + ".body", "unknown body '" + ps.body + "'",
                 "use the name of a body in 'bodies', or 'inertial'");
    return false;
  }
  *body = it->second;
  return true;
}

}  // namespace

void CompileForceElements(const ModelSpec& spec, Model* model, Diagnostics* diags) {
  Model& M = *model;
  std::map<std::string, int> body_index;
  for (int b = 0; b < M.num_bodies(); ++b) body_index[M.body(b).name] = b;
  std::set<std::string> names;
  for (const ForceElementSpec& fs : spec.force_elements) {
    const std::string field = "force_elements[" + fs.name + "]";
    if (fs.name.empty()) {
      diags->Error(fs.loc, field + ".name", "force element has no name");
      continue;
    }
    if (!names.insert(fs.name).second) {
      diags->Error(fs.loc, field + ".name", "duplicate force element name '" + fs.name + "'",
                   "give every force element a different name");
      continue;
    }
    ForceElement fe;
    fe.name = fs.name;
    fe.type = fs.type;
    int from = -1, to = -1;
    const bool ok_from = PointBody(body_index, fs.from, field + ".from", diags, &from);
    const bool ok_to = PointBody(body_index, fs.to, field + ".to", diags, &to);
    if (!ok_from || !ok_to) continue;
    if (from < 0 && to < 0) {
      diags->Error(fs.loc, field, "both points are on the inertial frame: the element does nothing",
                   "put at least one point on a body");
      continue;
    }
    if (!IsRotation(fs.from.R_BP0) || !IsRotation(fs.to.R_BP0)) {
      diags->Error(fs.loc, field + ".orientation", "a point orientation is not a rotation matrix");
      continue;
    }
    CompileBodyPoint(spec, M, from, fs.from, field + ".from", &fe.from, diags);
    CompileBodyPoint(spec, M, to, fs.to, field + ".to", &fe.to, diags);
    if (fs.type == ForceElementSpec::Type::kSpring) {
      if (fs.stiffness < 0.0 || fs.damping < 0.0 || fs.free_length < 0.0)
        diags->Error(fs.loc, field, "stiffness, damping and free_length must not be negative");
      SpringSpec law;
      law.present = true;
      law.stiffness = fs.stiffness;
      law.damping = fs.damping;
      law.neutral = fs.free_length;
      law.table_x = fs.table_length;
      law.table_force = fs.table_tension;
      law.loc = fs.loc;
      fe.law = CompileSpringLaw(law, field, diags);
      if (!fs.table_length.empty() && fs.stiffness != 0.0)
        diags->Warning(fs.loc, field + ".stiffness",
                       "stiffness is ignored: the table gives the tension", "remove one of the two");
      fe.preload = fs.preload;
      fe.tension_only = fs.tension_only;
    } else {
      // The potential 1/2 e^T K e needs a symmetric K; C must not generate energy.
      const double scale = std::max(1.0, fs.stiffness6.cwiseAbs().maxCoeff());
      if ((fs.stiffness6 - fs.stiffness6.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
        diags->Error(fs.loc, field + ".stiffness", "the bushing stiffness matrix is not symmetric",
                     "a conservative bushing has K = K^T");
        continue;
      }
      fe.K = 0.5 * (fs.stiffness6 + fs.stiffness6.transpose());
      fe.C = fs.damping6;
      const Eigen::Matrix<double, 6, 6> Cs = 0.5 * (fe.C + fe.C.transpose());
      const double cscale = std::max(1.0, Cs.cwiseAbs().maxCoeff());
      if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(Cs).eigenvalues().minCoeff() <
          -1e-9 * cscale)
        diags->Warning(fs.loc, field + ".damping",
                       "the damping matrix is not positive semi-definite: it can add energy");
    }
    M.force_elements_.push_back(fe);
  }
}

}  // namespace flexdyn
