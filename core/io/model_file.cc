#include "core/io/model_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "core/integration/simulator.h"
#include "core/io/atomic_file.h"
#include "core/io/matrix_file.h"
#include "core/io/model_file_control.h"
#include "core/io/model_file_environment.h"
#include "core/io/model_file_forces.h"
#include "core/io/model_file_geometry.h"
#include "core/io/spec_field_parse.h"
#include "core/io/units.h"
#include "core/io/yaml_section.h"

namespace flexdyn::io {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;
// Modal-integral bodies store N*N blocks c_jk (72 N^2 bytes); more modes than this is a typo.
constexpr int kMaxModalIntegralModes = 1000;

// ---------------------------------------------------------------------------------------------
// Small helpers

bool IsAngleCoordinate(int i) { return i < 3; }
Dimension CoordinateDimension(int i) { return IsAngleCoordinate(i) ? kAngle : kLength; }
Dimension GeneralizedForceDimension(int i) { return IsAngleCoordinate(i) ? kTorque : kForce; }


class Reader;

// The keys of one YAML map, checked against the allowed keys (unknown keys and duplicates are
// reported when the map is read).
class MapFields {
 public:
  MapFields(Reader* reader, const Item& item, const std::vector<std::string>& allowed,
            const std::string& what);
  bool ok() const { return ok_; }
  bool Has(const std::string& key) const { return entries_.count(key) > 0; }
  /// The value of `key` (its loc is the key's position if the value is empty).
  const Item* Find(const std::string& key) const {
    auto it = entries_.find(key);
    return it == entries_.end() ? nullptr : &it->second;
  }
  const Item& item() const { return item_; }
  /// Keys present, in file order.
  const std::vector<std::string>& keys() const { return order_; }

 private:
  Item item_;
  bool ok_ = false;
  std::map<std::string, Item> entries_;
  std::vector<std::string> order_;
};

class Reader : public SectionReader {
 public:
  Reader(std::string file, Diagnostics* diagnostics) : SectionReader(std::move(file), diagnostics) {}

  const std::string& file() const { return file_; }

  using SectionReader::Error;
  using SectionReader::Loc;
  SourceLoc Loc(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.line < 0) return SourceLoc{file_, 0, 0};
    return SourceLoc{file_, mark.line + 1, mark.column + 1};
  }
  void Error(const SourceLoc& loc, const std::string& field, const std::string& message,
             const std::string& hint = "") {
    diags_->Error(loc, field, message, hint);
  }
  Diagnostics* diagnostics() { return diags_; }

  // --- scalars ---------------------------------------------------------------------------

  bool String(const Item& item, std::string* value) {
    if (!ExpectScalar(item, "a string")) return false;
    *value = item.node.Scalar();
    return true;
  }

  // --- lists and matrices ----------------------------------------------------------------

  // A flat list of quantities, or {file: path} holding one row or one column.
  bool Vector(const Item& item, const Dimension& dimension, Eigen::VectorXd* value) {
    if (item.node.IsMap()) {
      Eigen::MatrixXd m;
      std::string origin;
      if (!SideFile(item, &m, &origin)) return false;
      if (m.rows() != 1 && m.cols() != 1) {
        Error(item, "expected a vector, but the side file" + origin + " holds a " +
                        std::to_string(m.rows()) + " x " + std::to_string(m.cols()) + " matrix",
              "write the numbers on one line or one per line");
        return false;
      }
      *value = m.rows() == 1 ? Eigen::VectorXd(m.row(0).transpose()) : Eigen::VectorXd(m.col(0));
      return true;
    }
    if (item.IsNull() || !item.node.IsSequence()) {
      Error(item, "expected a list of numbers, got " + DescribeNode(item.node),
            "write [v1, v2, ...]");
      return false;
    }
    Eigen::VectorXd v(static_cast<Eigen::Index>(item.node.size()));
    bool ok = true;
    for (size_t i = 0; i < item.node.size(); ++i) {
      const Item element = Child(item.node[i], item.field + "[" + std::to_string(i) + "]");
      double x = 0.0;
      if (element.node.IsSequence()) {
        Error(element, "expected a number, got a list", "this field is a flat list [v1, v2, ...]");
        ok = false;
        continue;
      }
      ok = Quantity(element, dimension, &x) && ok;
      v(static_cast<Eigen::Index>(i)) = x;
    }
    if (ok) *value = v;
    return ok;
  }

  bool VectorOfSize(const Item& item, const Dimension& dimension, int size,
                    Eigen::VectorXd* value) {
    Eigen::VectorXd v;
    if (!Vector(item, dimension, &v)) return false;
    if (v.size() != size) {
      Error(item, "expected " + std::to_string(size) + " values, got " + std::to_string(v.size()),
            "give exactly " + std::to_string(size) + " values");
      return false;
    }
    *value = v;
    return true;
  }

  bool Vector3(const Item& item, const Dimension& dimension, Eigen::Vector3d* value) {
    Eigen::VectorXd v;
    if (!VectorOfSize(item, dimension, 3, &v)) return false;
    *value = v;
    return true;
  }

  // A matrix given inline as a list of rows [[..], [..]], or as {file: path}. Inline entries may
  // carry units of `dimension`; side files are plain SI numbers. *origin is set for messages.
  bool Matrix(const Item& item, const Dimension& dimension, Eigen::MatrixXd* value,
              std::string* origin) {
    auto element = [&](const Item& e, double* x) { return Quantity(e, dimension, x); };
    return SectionReader::Matrix(item, element, value, origin);
  }

  bool CheckShape(const Item& item, const Eigen::MatrixXd& m, Eigen::Index rows,
                  Eigen::Index cols, const std::string& origin, const std::string& why) {
    if (m.rows() == rows && m.cols() == cols) return true;
    Error(item,
          "matrix is " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) + origin +
              ", expected " + std::to_string(rows) + " x " + std::to_string(cols) + " (" + why +
              ")",
          "give a " + std::to_string(rows) + " x " + std::to_string(cols) + " matrix");
    return false;
  }

  bool MatrixOfShape(const Item& item, const Dimension& dimension, Eigen::Index rows,
                     Eigen::Index cols, const std::string& why, Eigen::MatrixXd* value) {
    Eigen::MatrixXd m;
    std::string origin;
    if (!Matrix(item, dimension, &m, &origin)) return false;
    if (!CheckShape(item, m, rows, cols, origin, why)) return false;
    *value = m;
    return true;
  }

  // A list of `count` 3x3 matrices inline ([[[..],[..],[..]], ...]) or a side file holding them
  // stacked as a (3 count x 3) matrix.
  bool Matrix3List(const Item& item, size_t count, const std::string& why,
                   std::vector<Eigen::Matrix3d>* value) {
    std::vector<Eigen::Matrix3d> list;
    if (item.node.IsMap()) {
      Eigen::MatrixXd m;
      std::string origin;
      if (!SideFile(item, &m, &origin)) return false;
      origin = " (from side file" + origin + ")";
      if (!CheckShape(item, m, 3 * static_cast<Eigen::Index>(count), 3, origin,
                      why + ", stacked 3 x 3 blocks")) {
        return false;
      }
      for (size_t k = 0; k < count; ++k) list.push_back(m.block<3, 3>(3 * k, 0));
      *value = list;
      return true;
    }
    if (item.IsNull() || !item.node.IsSequence()) {
      Error(item, "expected a list of 3 x 3 matrices or {file: path}, got " +
                      DescribeNode(item.node));
      return false;
    }
    if (item.node.size() != count) {
      Error(item,
            "expected " + std::to_string(count) + " 3 x 3 matrices (" + why + "), got " +
                std::to_string(item.node.size()),
            "give one 3 x 3 matrix per entry");
      return false;
    }
    bool ok = true;
    for (size_t k = 0; k < count; ++k) {
      const Item element = Child(item.node[k], item.field + "[" + std::to_string(k) + "]");
      Eigen::MatrixXd m;
      if (!MatrixOfShape(element, kDimensionless, 3, 3, "each entry is 3 x 3", &m)) {
        ok = false;
        continue;
      }
      list.push_back(m);
    }
    if (ok) *value = list;
    return ok;
  }

  // A two-column table [[x, y], ...] (inline entries with units of the column dimensions) or a
  // side file with two columns in SI. At least two rows; x strictly increasing.
  bool Table(const Item& item, const Dimension& x_dimension, const Dimension& y_dimension,
             const std::string& x_name, std::vector<double>* x, std::vector<double>* y) {
    Eigen::MatrixXd m;
    std::string origin;
    if (item.node.IsMap()) {
      if (!SideFile(item, &m, &origin)) return false;
      origin = " (from side file" + origin + ")";
      if (m.cols() != 2) {
        Error(item, "table has " + std::to_string(m.cols()) + " columns" + origin +
                        ", expected 2 (" + x_name + ", value)");
        return false;
      }
    } else {
      if (item.IsNull() || !item.node.IsSequence()) {
        Error(item, "expected a table [[" + x_name + ", value], ...], got " +
                        DescribeNode(item.node));
        return false;
      }
      m.resize(static_cast<Eigen::Index>(item.node.size()), 2);
      bool ok = true;
      for (size_t i = 0; i < item.node.size(); ++i) {
        const Item row = Child(item.node[i], item.field + "[" + std::to_string(i) + "]");
        if (!row.node.IsSequence() || row.node.size() != 2) {
          Error(row, "expected a pair [" + x_name + ", value], got " + DescribeNode(row.node) +
                         (row.node.IsSequence() ? " of " + std::to_string(row.node.size()) : ""),
                "each table row is [" + x_name + ", value]");
          ok = false;
          continue;
        }
        ok = Quantity(Child(row.node[0], row.field + "[0]"), x_dimension, &m(i, 0)) && ok;
        ok = Quantity(Child(row.node[1], row.field + "[1]"), y_dimension, &m(i, 1)) && ok;
      }
      if (!ok) return false;
    }
    if (m.rows() < 2) {
      Error(item, "table needs at least 2 rows, got " + std::to_string(m.rows()) + origin);
      return false;
    }
    for (Eigen::Index i = 1; i < m.rows(); ++i) {
      if (!(m(i, 0) > m(i - 1, 0))) {
        Error(item, "table " + x_name + " values must increase strictly; row " +
                        std::to_string(i) + " (" + std::to_string(m(i, 0)) +
                        ") does not exceed row " + std::to_string(i - 1) + origin);
        return false;
      }
    }
    x->assign(m.col(0).data(), m.col(0).data() + m.rows());
    y->assign(m.col(1).data(), m.col(1).data() + m.rows());
    return true;
  }

  // A map node check that tolerates an absent (optional) section.
};

MapFields::MapFields(Reader* reader, const Item& item, const std::vector<std::string>& allowed,
                     const std::string& what)
    : item_(item) {
  ok_ = reader->MapEntries(item, allowed, what, &entries_, &order_);
}

// ---------------------------------------------------------------------------------------------
// The model reader

struct BodyInfo {
  int index = -1;
  bool flexible = false;
  bool finite_element = false;
  int num_modes = 0;
  int num_nodes = 0;
  // With `modes: [k1, ...]`: the modes the integrals / mode shapes were given for (every mode;
  // 0 without a list). Points on the body may be given for these too (ModalColumns).
  Eigen::Index mode_source_count = 0;
};

// Where the second YAML document of `text` starts: its '---' (or, after a '...', its first
// token), from yaml-cpp's document-start events; a null mark if there is none.
YAML::Mark SecondDocumentStart(const std::string& text) {
  struct DocumentStarts : YAML::EventHandler {
    std::vector<YAML::Mark> marks;
    void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
  };
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  try {
    while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
    }
  } catch (const YAML::Exception&) {
    // Only reached for a text that YAML::LoadAll read; a failure just leaves the line unknown.
  }
  return starts.marks.size() < 2 ? YAML::Mark::null_mark() : starts.marks[1];
}

class ModelReader {
 public:
  ModelReader(const std::string& file, Diagnostics* diagnostics)
      : r_(file, diagnostics), diags_(diagnostics) {}

  ModelSpec Read(const std::string& text);

 private:
  void ReadSimulation(const Item& item, SimulationSpec* sim);
  void ReadBody(const Item& item, size_t index, BodySpec* body);
  void ReadInertia(const Item& item, Eigen::Matrix3d* inertia);
  void ReadFlexible(const Item& item, BodySpec* body);
  void ReadModalIntegrals(const Item& item, int modes_given, FlexibleSpec* flex);
  void ReadFiniteElement(const Item& item, int modes_given, FlexibleSpec* flex);
  void ReadStiffnessAndDamping(const MapFields& fields, FlexibleSpec* flex);
  // `modes: [k1, k2, ...]` (docs/model-format.md "Flexible bodies"): a per-mode vector or an
  // N x N matrix of the flexible section may be given for the N chosen modes or for all
  // mode_source_count_ mode-shape columns (then the chosen entries are taken).
  bool ModalVector(const Item& item, const Dimension& dimension, const FlexibleSpec& flex,
                   Eigen::VectorXd* value);
  bool ModalMatrix(const Item& item, const Dimension& dimension, const FlexibleSpec& flex,
                   Eigen::MatrixXd* value);
  // What points on the flexible bodies read need for their modal_translation / modal_rotation
  // (SectionReader::ModalColumns): of one body, and of all of them for the section readers.
  BodyModes ModesOf(const BodyInfo& info) const;
  BodyModesByName ModesOfBodies() const;
  void ReadGeometricStiffness(const Item& item, FlexibleSpec* flex);
  void ReadHinge(const Item& item, size_t index, HingeSpec* hinge);
  void ReadHingePoint(const Item& item, HingePointSpec* point);
  void ReadMisalignment(const Item& item, Eigen::Matrix3d* R_BP0);
  bool ExpandJointType(const MapFields& fields, const HingeSpec& hinge,
                       std::array<CoordinateSpec, 6>* coordinates);
  void ReadCoordinate(const Item& item, int i, CoordinateSpec* coordinate);
  void ReadInitialAttitude(const MapFields& fields, HingeSpec* hinge);
  void ReadSpring(const Item& item, int i, SpringSpec* spring);
  void ReadActuator(const Item& item, int i, ActuatorSpec* actuator);
  void ReadCommanded(const MapFields& f, const Item& item, int i, CommandedSpec* commanded);
  void ReadPrescribed(const Item& item, int i, TimeFunctionSpec* function);

  const BodyInfo* FindBody(const std::string& name) const {
    auto it = body_info_.find(name);
    return it == body_info_.end() ? nullptr : &it->second;
  }

  Reader r_;
  Diagnostics* diags_;
  Eigen::Index mode_source_count_ = 0;  // mode-shape columns of the body being read (modes list)
  ModelSpec spec_;
  std::map<std::string, BodyInfo> body_info_;
  std::map<std::string, int> hinge_lines_;  // hinge name -> line of first use
  std::vector<std::string> body_names_;
};

ModelSpec ModelReader::Read(const std::string& text) {
  spec_.source_file = r_.file();
  YAML::Node root;
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::DeepRecursion& e) {
    r_.Error(r_.Loc(e.mark), "", "YAML syntax error: lists or maps are nested too deeply",
             "a model file needs only a few levels of nesting; check for runaway brackets");
    return spec_;
  } catch (const YAML::ParserException& e) {
    std::string hint =
        "check the indentation (spaces, not tabs), the ':' after each key, and matching "
        "brackets and quotes";
    if (e.msg.find("flow not found") != std::string::npos) {
      hint = "a '{' or '[' opened before this point is not closed";
    }
    r_.Error(r_.Loc(e.mark), "", "YAML syntax error: " + e.msg, hint);
    return spec_;
  }
  if (!documents.empty()) root = documents.front();
  // A second document ('---' after the first) would be ignored silently: an error at its '---'.
  if (documents.size() > 1) {
    r_.Error(r_.Loc(SecondDocumentStart(text)), "",
             "a second YAML document starts here; a model file holds one document",
             "remove the '---' line and what follows it, or merge the two documents");
  }
  const Item root_item{root, SourceLoc{r_.file(), 1, 1}, ""};
  if (root.IsNull()) {
    r_.Error(root_item, "the model file is empty", "start the file with 'flexdyn_model: 1'");
    return spec_;
  }
  if (!root.IsMap()) {
    r_.Error(r_.Child(root, ""), "the model file must be a map of sections, got " +
                                     DescribeNode(root),
             "start the file with 'flexdyn_model: 1'");
    return spec_;
  }

  // The version decides how the rest is read, so it is checked before anything else.
  // Const lookups: yaml-cpp's non-const operator[] may add the key.
  const YAML::Node version_node = static_cast<const YAML::Node&>(root)["flexdyn_model"];
  if (!version_node.IsDefined()) {
    r_.Error(root_item.loc, "flexdyn_model",
             "missing format version: this is not a FlexDyn model file",
             "start the file with 'flexdyn_model: " + std::to_string(kModelFormatVersion) + "'");
    return spec_;
  }
  {
    int version = 0;
    const Item version_item = r_.Child(version_node, "flexdyn_model");
    if (!r_.Integer(version_item, &version)) return spec_;
    if (version != kModelFormatVersion) {
      r_.Error(version_item,
               "unsupported format version " + std::to_string(version) +
                   "; this FlexDyn reads version " + std::to_string(kModelFormatVersion),
               version > kModelFormatVersion ? "the file was written by a newer FlexDyn; update"
                                             : "write 'flexdyn_model: 1'");
      return spec_;
    }
    spec_.format_version = version;
  }

  std::vector<std::string> top_keys = {"flexdyn_model", "name", "bodies", "hinges", "simulation"};
  for (const std::string& key : EnvironmentSectionKeys()) top_keys.push_back(key);
  for (const std::string& key : ControllerSectionKeys()) top_keys.push_back(key);
  for (const std::string& key : GeometrySectionKeys()) top_keys.push_back(key);
  for (const std::string& key : ForceElementSectionKeys()) top_keys.push_back(key);
  const MapFields top(&r_, root_item, top_keys, "the top level of the model file");
  if (const Item* name = top.Find("name")) {
    r_.String(*name, &spec_.name);
  } else {
    spec_.name = std::filesystem::path(r_.file()).stem().string();
  }
  if (const Item* sim = top.Find("simulation")) {
    ReadSimulation(*sim, &spec_.simulation);
  } else {
    spec_.simulation.loc = root_item.loc;
  }

  // Bodies first: hinges refer to them by name and need their mode and node counts.
  const Item* bodies = top.Find("bodies");
  if (bodies == nullptr || bodies->IsNull()) {
    r_.Error(bodies ? *bodies : Item{root, root_item.loc, "bodies"},
             "the model has no bodies", "add a 'bodies:' list with at least one body");
  } else if (!bodies->node.IsSequence()) {
    r_.Error(*bodies, "expected a list of bodies, got " + DescribeNode(bodies->node),
             "write each body as an item '- name: ...'");
  } else {
    for (size_t i = 0; i < bodies->node.size(); ++i) {
      BodySpec body;
      ReadBody(r_.Child(bodies->node[i], "bodies[" + std::to_string(i) + "]"), i, &body);
      spec_.bodies.push_back(std::move(body));
    }
    if (bodies->node.size() == 0) {
      r_.Error(*bodies, "the model has no bodies", "add at least one body");
    }
  }

  const Item* hinges = top.Find("hinges");
  if (hinges == nullptr || hinges->IsNull()) {
    if (!spec_.bodies.empty()) {
      r_.Error(hinges ? *hinges : Item{root, root_item.loc, "hinges"},
               "the model has no hinges",
               "add a 'hinges:' list; the first hinge joins 'inertial' to the first body");
    }
  } else if (!hinges->node.IsSequence()) {
    r_.Error(*hinges, "expected a list of hinges, got " + DescribeNode(hinges->node),
             "write each hinge as an item '- name: ...'");
  } else {
    for (size_t i = 0; i < hinges->node.size(); ++i) {
      HingeSpec hinge;
      ReadHinge(r_.Child(hinges->node[i], "hinges[" + std::to_string(i) + "]"), i, &hinge);
      spec_.hinges.push_back(std::move(hinge));
    }
  }
  // Sensors and force-element points on a body with a modes list: 3 x N or 3 x every mode.
  const BodyModesByName body_modes = ModesOfBodies();
  ReadEnvironmentSections(root, r_.file(), diags_, body_modes, &spec_);  // model_file_environment.cc
  ReadControllerSection(root, r_.file(), diags_, &spec_.controllers);  // model_file_control.cc
  ReadForceElementSection(root, r_.file(), diags_, body_modes, &spec_);  // model_file_forces.cc
  if (const Item* layout = top.Find("layout"))  // model_file_geometry.cc
    ReadLayoutSection(*layout, spec_, r_.file(), diags_, &spec_.layout);
  return spec_;
}

// ---------------------------------------------------------------------------------------------
// simulation:

void ModelReader::ReadSimulation(const Item& item, SimulationSpec* sim) {
  sim->loc = item.loc;
  const MapFields f(&r_, item, {"t_end", "output_step", "rtol", "atol", "max_step", "method"},
                    "simulation");
  if (!f.ok()) return;
  // The checks are the simulator's (integration::CheckSimulationSetting), so that the model file
  // and the command line word them alike. Returns the item if its value was taken.
  auto setting = [&](const char* key, const Dimension& dim, double* value) -> const Item* {
    const Item* v = f.Find(key);
    if (v == nullptr) return nullptr;
    double x = 0.0;
    if (!r_.Quantity(*v, dim, &x)) return nullptr;
    if (const auto problem = integration::CheckSimulationSetting(key, x)) {
      r_.Error(*v, problem->message, problem->hint);
      return nullptr;
    }
    *value = x;
    return v;
  };
  const Item* t_end = setting("t_end", kTime, &sim->t_end);
  const Item* output_step = setting("output_step", kTime, &sim->output_step);
  setting("rtol", kDimensionless, &sim->rtol);
  setting("atol", kDimensionless, &sim->atol);
  const Item* max_step = setting("max_step", kTime, &sim->max_step);
  // Steps below the time resolution of t_end are lost in round-off: reported at the step, or at
  // t_end when the step is the default. Not when t_end itself was wrong (the default is not it).
  if (t_end != nullptr || f.Find("t_end") == nullptr) {
    auto resolution = [&](const char* key, const Item* taken, const Item* written, double step) {
      if (taken == nullptr && written != nullptr) return;  // the step had its own error
      const Item* at = taken != nullptr ? taken : t_end;
      if (at == nullptr) return;  // both defaults
      if (const auto problem = integration::CheckStepResolution(key, step, sim->t_end))
        r_.Error(*at, problem->message, problem->hint);
    };
    resolution("output_step", output_step, f.Find("output_step"), sim->output_step);
    if (sim->max_step > 0.0) resolution("max_step", max_step, f.Find("max_step"), sim->max_step);
  }
  if (output_step != nullptr && sim->output_step > sim->t_end) {
    r_.Warning(
        *output_step,
        "output_step is longer than t_end: only the initial and the final state will be output");
  }
  if (const Item* v = f.Find("method")) {
    std::string method;
    if (r_.Choice(*v, {"adams", "bdf"}, &method)) {
      sim->method = method == "bdf" ? IntegrationMethod::kBdf : IntegrationMethod::kAdams;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// bodies:

void ModelReader::ReadBody(const Item& raw_item, size_t index, BodySpec* body) {
  Item item = raw_item;
  body->loc = item.loc;
  if (!item.node.IsMap()) {
    r_.Error(item, "expected a body (a map with name, mass, inertia, ...), got " +
                       DescribeNode(item.node));
    return;
  }
  // Name first, so the field paths of everything else can use it.
  const YAML::Node name_node = static_cast<const YAML::Node&>(item.node)["name"];
  if (name_node.IsDefined() && name_node.IsScalar()) {
    const std::string name = name_node.Scalar();
    if (IsValidName(name)) item.field = "bodies[" + name + "]";
  }
  const MapFields f(&r_, item,
                    {"name", "mass", "center_of_mass", "first_moment", "inertia", "flexible",
                     "geometry"},
                    "a body");
  if (const Item* name = f.Find("name")) {
    if (r_.String(*name, &body->name)) {
      if (!IsValidName(body->name)) {
        r_.Error(*name, "body name " + Quote(body->name) + " is not a valid name",
                 "use letters, digits, '_' and '-', starting with a letter or '_'");
      } else if (body->name == kInertialBodyName) {
        r_.Error(*name, "'inertial' is reserved for the ground",
                 "give the body another name");
      } else if (FindBody(body->name) != nullptr) {
        r_.Error(*name,
                 "duplicate body name " + Quote(body->name) + " (first used at line " +
                     std::to_string(spec_.bodies[FindBody(body->name)->index].loc.line) + ")",
                 "give every body a different name");
      } else {
        BodyInfo info;
        info.index = static_cast<int>(index);
        body_info_[body->name] = info;
        body_names_.push_back(body->name);
      }
    }
  } else {
    r_.Error(item, "body has no name", "add 'name: <body name>'");
  }

  bool mass_ok = false;
  if (const Item* mass = f.Find("mass")) {
    if (r_.Quantity(*mass, kMass, &body->mass)) {
      if (!(body->mass > 0.0)) {
        r_.Error(*mass, "mass must be positive, got " + mass->node.Scalar(), "give a mass > 0");
      } else {
        mass_ok = true;
      }
    }
  }
  const Item* cm = f.Find("center_of_mass");
  const Item* first_moment = f.Find("first_moment");
  if (cm != nullptr && first_moment != nullptr) {
    r_.Error(*first_moment, "give either center_of_mass or first_moment, not both",
             "first_moment = mass * center_of_mass");
  } else if (cm != nullptr) {
    Eigen::Vector3d p_BoBcm_B;
    if (r_.Vector3(*cm, kLength, &p_BoBcm_B) && mass_ok) body->first_moment_B = body->mass * p_BoBcm_B;
  } else if (first_moment != nullptr) {
    r_.Vector3(*first_moment, kFirstMoment, &body->first_moment_B);
  }
  const Item* inertia = f.Find("inertia");
  if (inertia != nullptr) ReadInertia(*inertia, &body->inertia_B);

  const Item* flexible = f.Find("flexible");
  if (flexible != nullptr) ReadFlexible(*flexible, body);

  const bool fe = body->flexible && body->flexible->source == FlexibleSpec::Source::kFiniteElement;
  const bool any_given = f.Has("mass") || cm != nullptr || first_moment != nullptr ||
                         inertia != nullptr;
  body->mass_properties_given = !fe || any_given;
  if (!fe || any_given) {
    const std::string why =
        fe ? "an FE body's mass properties are computed from the FE model; give mass and inertia "
             "together (kept for a consistency check) or neither"
           : "";
    if (!f.Has("mass")) r_.Error(f.item(), "body has no mass", fe ? why : "add 'mass: <kg>'");
    if (inertia == nullptr) {
      r_.Error(f.item(), "body has no inertia",
               fe ? why : "add 'inertia: {xx: .., yy: .., zz: ..}' in kg m^2 about the body reference point");
    }
  }
  if (body_info_.count(body->name) && body_info_[body->name].index == static_cast<int>(index) &&
      body->flexible) {
    BodyInfo& info = body_info_[body->name];
    info.flexible = true;
    info.finite_element = fe;
    info.num_modes = body->flexible->num_modes;
    info.num_nodes = static_cast<int>(body->flexible->fe.node_positions_B.rows());
    info.mode_source_count = body->flexible->mode_numbers.empty() ? 0 : mode_source_count_;
  }
  // Display shapes last: fe_mesh triangles are checked against the FE nodes just read.
  if (const Item* geometry = f.Find("geometry"))
    ReadBodyGeometry(*geometry, *body, r_.file(), diags_, &body->geometry);  // model_file_geometry.cc
}

void ModelReader::ReadInertia(const Item& item, Eigen::Matrix3d* inertia) {
  if (item.node.IsSequence()) {
    Eigen::MatrixXd m;
    if (!r_.MatrixOfShape(item, kInertia, 3, 3, "the inertia matrix", &m)) return;
    const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
    if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
      r_.Error(item, "inertia matrix is not symmetric",
               "the entry in row i, column j must equal the one in row j, column i");
      return;
    }
    *inertia = 0.5 * (m + m.transpose());  // exactly symmetric
    return;
  }
  const MapFields f(&r_, item, {"xx", "yy", "zz", "xy", "xz", "yz"},
                    "an inertia {xx, yy, zz, xy, xz, yz} or a 3 x 3 list");
  if (!f.ok()) return;
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  const char* keys[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  const int rows[6] = {0, 1, 2, 0, 0, 1};
  const int cols[6] = {0, 1, 2, 1, 2, 2};
  bool ok = true;
  for (int k = 0; k < 6; ++k) {
    const Item* v = f.Find(keys[k]);
    if (v == nullptr) {
      if (k < 3) {
        r_.Error(f.item(), std::string("inertia has no '") + keys[k] + "'",
                 "give xx, yy and zz; xy, xz, yz default to 0");
        ok = false;
      }
      continue;
    }
    double x = 0.0;
    if (!r_.Quantity(*v, kInertia, &x)) {
      ok = false;
      continue;
    }
    // Entries of the inertia matrix: xy = J(0,1) = -integral x y dm (docs/model-format.md).
    J(rows[k], cols[k]) = x;
    J(cols[k], rows[k]) = x;
  }
  if (ok) *inertia = J;
}

void ModelReader::ReadFlexible(const Item& item, BodySpec* body) {
  FlexibleSpec flex;
  flex.loc = item.loc;
  const MapFields f(&r_, item,
                    {"modes", "modal_integrals", "finite_element", "stiffness", "damping",
                     "geometric_stiffness", "initial"},
                    "flexible");
  if (!f.ok()) return;
  int modes_given = 0;
  mode_source_count_ = 0;
  if (const Item* modes = f.Find("modes"); modes != nullptr && modes->node.IsSequence()) {
    // modes: [k1, k2, ...], 1-based mode numbers (mode-shape columns, or columns of the modal
    // integrals), increasing
    for (size_t i = 0; i < modes->node.size(); ++i) {
      const Item element = r_.Child(modes->node[i], modes->field + "[" + std::to_string(i) + "]");
      int k = 0;
      if (!r_.Integer(element, &k)) {
        flex.mode_numbers.clear();
        break;
      }
      if (k < 1 || (!flex.mode_numbers.empty() && k <= flex.mode_numbers.back())) {
        r_.Error(element, "mode numbers must be 1-based and increasing, got " + element.node.Scalar(),
                 "list the chosen mode-shape columns in ascending order, e.g. modes: [1, 2, 4]");
        flex.mode_numbers.clear();
        break;
      }
      flex.mode_numbers.push_back(k);
    }
    if (modes->node.size() == 0) r_.Error(*modes, "modes lists no mode", "remove the 'flexible' section for a rigid body");
    modes_given = static_cast<int>(flex.mode_numbers.size());
  } else if (modes != nullptr) {
    if (r_.Integer(*modes, &modes_given) && modes_given < 1) {
      r_.Error(*modes, "modes must be at least 1, got " + modes->node.Scalar(),
               "a body without modes is rigid: remove the 'flexible' section");
      modes_given = 0;
    }
  }
  const Item* integrals = f.Find("modal_integrals");
  const Item* fe = f.Find("finite_element");
  if (integrals != nullptr && fe != nullptr) {
    r_.Error(*fe, "give either modal_integrals or finite_element, not both");
    return;
  }
  if (integrals == nullptr && fe == nullptr) {
    r_.Error(item, "flexible body has neither modal_integrals nor finite_element",
             "describe the flexibility by 'modal_integrals:' or 'finite_element:'");
    return;
  }
  if (integrals != nullptr) {
    flex.source = FlexibleSpec::Source::kModalIntegrals;
    ReadModalIntegrals(*integrals, modes_given, &flex);
  } else {
    flex.source = FlexibleSpec::Source::kFiniteElement;
    ReadFiniteElement(*fe, modes_given, &flex);
  }
  if (flex.num_modes <= 0) {
    // The mode count could not be established; later sizes cannot be checked.
    body->flexible = flex;
    return;
  }
  const Eigen::Index n = flex.num_modes;
  flex.stiffness = Eigen::MatrixXd::Zero(n, n);
  flex.damping = Eigen::MatrixXd::Zero(n, n);
  flex.xi0 = Eigen::VectorXd::Zero(n);
  flex.xi_dot0 = Eigen::VectorXd::Zero(n);
  ReadStiffnessAndDamping(f, &flex);
  if (const Item* g = f.Find("geometric_stiffness")) ReadGeometricStiffness(*g, &flex);
  if (const Item* initial = f.Find("initial")) {
    const MapFields fi(&r_, *initial, {"xi", "xi_dot"}, "initial modal state");
    if (const Item* xi = fi.Find("xi")) ModalVector(*xi, kDimensionless, flex, &flex.xi0);
    if (const Item* xi_dot = fi.Find("xi_dot")) {
      ModalVector(*xi_dot, kDimensionless, flex, &flex.xi_dot0);
    }
  }
  body->flexible = flex;
}

void ModelReader::ReadModalIntegrals(const Item& item, int modes_given, FlexibleSpec* flex) {
  const MapFields f(&r_, item, {"a", "e", "d0", "b", "c"}, "modal_integrals");
  if (!f.ok()) return;
  ModalIntegralsSpec& mi = flex->integrals;
  const Item* a = f.Find("a");
  if (a == nullptr) {
    r_.Error(item, "modal_integrals has no 'a' (3 x N, integral of phi dm, CR-144020 eq. II-33)",
             "add 'a:'");
    return;
  }
  Eigen::MatrixXd a_matrix;
  std::string origin;
  if (!r_.Matrix(*a, kDimensionless, &a_matrix, &origin)) return;
  // `modes: [k1, k2, ...]` chooses modes as for a finite_element body: the integrals are given
  // either for the chosen modes only (as a model is written back) or for all the modes the
  // integrals were computed for (a has more columns): then the chosen columns of a and d0, rows
  // and columns of e, blocks b_j and c_jk are taken below, and the flexible section's per-mode
  // entries may be given for all of them too (mode_source_count_, ModalVector/ModalMatrix).
  const std::vector<int>& chosen = flex->mode_numbers;
  const Eigen::Index num_chosen = static_cast<Eigen::Index>(chosen.size());
  const bool pick = !chosen.empty() && a_matrix.rows() == 3 && a_matrix.cols() != num_chosen;
  if (pick && chosen.back() > a_matrix.cols()) {
    r_.Error(*a, "modes lists mode " + std::to_string(chosen.back()) + " but a has only " +
                     std::to_string(a_matrix.cols()) + " columns" + origin,
             "list modes 1.." + std::to_string(a_matrix.cols()) +
                 ", or give the integrals of the listed modes only");
    return;
  }
  // n: the modes in the given matrices (all of them when picking)
  const Eigen::Index n = pick ? a_matrix.cols() : modes_given > 0 ? modes_given : a_matrix.cols();
  if (!r_.CheckShape(*a, a_matrix, 3, n, origin,
                     !chosen.empty() ? "3 x N for the listed modes, or 3 x every mode"
                     : modes_given > 0 ? "3 x modes" : "3 x N, N = number of modes")) {
    return;
  }
  if (n < 1) {
    r_.Error(*a, "a has no columns: the number of modes is 0", "give a as 3 rows of N values");
    return;
  }
  if (n > kMaxModalIntegralModes) {
    r_.Error(*a, "modal_integrals with " + std::to_string(n) + " modes: at most " +
                     std::to_string(kMaxModalIntegralModes) + " are supported");
    return;
  }
  flex->num_modes = static_cast<int>(pick ? num_chosen : n);
  if (!chosen.empty()) mode_source_count_ = n;
  mi.a = a_matrix;
  const std::string why_nn = "N x N for N = " + std::to_string(n) + " modes";
  const std::string why_3n = "3 x N for N = " + std::to_string(n) + " modes";
  if (const Item* e = f.Find("e")) {
    r_.MatrixOfShape(*e, kDimensionless, n, n, why_nn, &mi.e);
  } else {
    mi.e = Eigen::MatrixXd::Identity(n, n);
  }
  if (const Item* d0 = f.Find("d0")) {
    r_.MatrixOfShape(*d0, kDimensionless, 3, n, why_3n, &mi.d0);
  } else {
    r_.Error(item, "modal_integrals has no 'd0' (3 x N, CR-144020 eq. II-36)", "add 'd0:'");
  }
  if (const Item* b = f.Find("b")) {
    r_.Matrix3List(*b, static_cast<size_t>(n), "N = " + std::to_string(n) + " blocks b_j", &mi.b);
  } else {
    mi.b.assign(static_cast<size_t>(n), Eigen::Matrix3d::Zero());
  }
  if (const Item* c = f.Find("c")) {
    r_.Matrix3List(*c, static_cast<size_t>(n * n),
                   "N*N = " + std::to_string(n * n) + " blocks c_jk, index j*N+k", &mi.c);
  } else {
    mi.c.assign(static_cast<size_t>(n * n), Eigen::Matrix3d::Zero());
  }
  if (!pick) return;
  // The chosen modes' integrals: mode j of the body is mode chosen[j] of the given matrices.
  const auto col = [&](Eigen::Index j) { return static_cast<Eigen::Index>(chosen[static_cast<size_t>(j)] - 1); };
  const Eigen::Index m = num_chosen;
  if (mi.a.cols() == n) mi.a = ListedModes(mi.a, chosen, false);
  if (mi.d0.rows() == 3 && mi.d0.cols() == n) mi.d0 = ListedModes(mi.d0, chosen, false);
  if (mi.e.rows() == n && mi.e.cols() == n) mi.e = ListedModes(mi.e, chosen, true);
  if (mi.b.size() == static_cast<size_t>(n)) {
    std::vector<Eigen::Matrix3d> picked;
    for (Eigen::Index j = 0; j < m; ++j) picked.push_back(mi.b[static_cast<size_t>(col(j))]);
    mi.b = picked;
  }
  if (mi.c.size() == static_cast<size_t>(n * n)) {
    std::vector<Eigen::Matrix3d> picked;  // c_jk at index j*N+k
    for (Eigen::Index j = 0; j < m; ++j)
      for (Eigen::Index k = 0; k < m; ++k) picked.push_back(mi.c[static_cast<size_t>(col(j) * n + col(k))]);
    mi.c = picked;
  }
}

void ModelReader::ReadFiniteElement(const Item& item, int modes_given, FlexibleSpec* flex) {
  const MapFields f(&r_, item,
                    {"nodes", "mass_matrix", "mode_shapes", "dof_order", "beam_elements",
                     "root_node"},
                    "finite_element");
  if (!f.ok()) return;
  FiniteElementSpec& fe = flex->fe;
  const Item* nodes = f.Find("nodes");
  Eigen::Index num_nodes = 0;
  if (nodes == nullptr) {
    r_.Error(item, "finite_element has no 'nodes' (n x 3 node positions in B, m)", "add 'nodes:'");
  } else {
    Eigen::MatrixXd p;
    std::string origin;
    if (r_.Matrix(*nodes, kLength, &p, &origin)) {
      num_nodes = p.rows();
      if (r_.CheckShape(*nodes, p, std::max<Eigen::Index>(num_nodes, 1), 3, origin,
                        "one row x, y, z per node")) {
        fe.node_positions_B = p;
      } else {
        num_nodes = 0;
      }
    }
  }
  const Eigen::Index dofs = 6 * num_nodes;
  std::string order = "node";
  if (const Item* v = f.Find("dof_order")) r_.Choice(*v, {"node", "report"}, &order);
  // Report order (CR-144020 eq. A-6): all x, all y, all z, all rx, all ry, all rz. Row
  // from_report[k] of the report-ordered matrix is row k (= 6 node + component) in node order.
  std::vector<Eigen::Index> from_report(static_cast<size_t>(dofs));
  for (Eigen::Index node = 0; node < num_nodes; ++node)
    for (Eigen::Index c = 0; c < 6; ++c) from_report[6 * node + c] = c * num_nodes + node;
  auto to_node_order_rows = [&](const Eigen::MatrixXd& m) {
    Eigen::MatrixXd out(m.rows(), m.cols());
    for (Eigen::Index k = 0; k < dofs; ++k) out.row(k) = m.row(from_report[k]);
    return out;
  };

  const std::string why_dofs =
      "6 DOFs per node, " + std::to_string(num_nodes) + " nodes";
  if (const Item* mass = f.Find("mass_matrix")) {
    Eigen::MatrixXd m;
    std::string origin;
    if (r_.Matrix(*mass, kDimensionless, &m, &origin) && num_nodes > 0 &&
        r_.CheckShape(*mass, m, dofs, dofs, origin, why_dofs)) {
      if (order == "report") m = to_node_order_rows(to_node_order_rows(m).transpose()).transpose();
      const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
      if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
        r_.Error(*mass, "mass_matrix" + origin + " is not symmetric",
                 "give the full symmetric matrix, not one triangle");
      } else {
        fe.mass_matrix = 0.5 * (m + m.transpose());
      }
    }
  } else {
    r_.Error(item, "finite_element has no 'mass_matrix' (6n x 6n)", "add 'mass_matrix:'");
  }
  if (const Item* shapes = f.Find("mode_shapes")) {
    Eigen::MatrixXd m;
    std::string origin;
    if (r_.Matrix(*shapes, kDimensionless, &m, &origin) && num_nodes > 0 &&
        r_.CheckShape(*shapes, m, dofs, std::max<Eigen::Index>(m.cols(), 1), origin,
                      "rows = " + why_dofs)) {
      const std::vector<int>& chosen = flex->mode_numbers;
      if (!chosen.empty() && m.cols() != static_cast<Eigen::Index>(chosen.size()) &&
          chosen.back() > m.cols()) {
        r_.Error(*shapes,
                 "modes lists mode " + std::to_string(chosen.back()) + " but mode_shapes has only " +
                     std::to_string(m.cols()) + " columns" + origin,
                 "list mode-shape columns 1.." + std::to_string(m.cols()));
      } else if (!chosen.empty()) {
        // Either all columns (take the chosen ones) or exactly the chosen ones (as written back).
        if (order == "report") m = to_node_order_rows(m);
        mode_source_count_ = m.cols();
        if (m.cols() != static_cast<Eigen::Index>(chosen.size())) m = ListedModes(m, chosen, false);
        fe.mode_shapes = m;
        flex->num_modes = static_cast<int>(chosen.size());
      } else if (modes_given > m.cols()) {
        r_.Error(*shapes,
                 "modes is " + std::to_string(modes_given) + " but mode_shapes has only " +
                     std::to_string(m.cols()) + " columns" + origin,
                 "lower 'modes' or give more mode shapes");
      } else {
        const Eigen::Index n = modes_given > 0 ? modes_given : m.cols();
        if (order == "report") m = to_node_order_rows(m);
        fe.mode_shapes = m.leftCols(n);
        flex->num_modes = static_cast<int>(n);
      }
    }
  } else {
    r_.Error(item, "finite_element has no 'mode_shapes' (6n x N)", "add 'mode_shapes:'");
  }
  if (const Item* root = f.Find("root_node")) {
    if (r_.Integer(*root, &fe.root_node) && num_nodes > 0 &&
        (fe.root_node < 0 || fe.root_node >= num_nodes)) {
      r_.Error(*root, "root_node " + std::to_string(fe.root_node) + " is not a node (0 to " +
                          std::to_string(num_nodes - 1) + ")",
               "node indices are 0-based rows of 'nodes'");
    }
  }
  if (const Item* beams = f.Find("beam_elements")) {
    Eigen::MatrixXd m;
    std::string origin;
    if (r_.Matrix(*beams, kDimensionless, &m, &origin) &&
        r_.CheckShape(*beams, m, m.rows(), 2, origin, "one [node_a, node_b] pair per element")) {
      for (Eigen::Index k = 0; k < m.rows(); ++k) {
        const double a = m(k, 0), b = m(k, 1);
        const bool integral = a == std::floor(a) && b == std::floor(b);
        if (!integral || a < 0 || b < 0 || (num_nodes > 0 && (a >= num_nodes || b >= num_nodes)) ||
            a == b) {
          r_.Error(*beams,
                   "beam element " + std::to_string(k) + " [" + FormatNumber(a) + ", " +
                       FormatNumber(b) + "]" + origin + " does not join two different nodes",
                   "node indices are 0-based rows of 'nodes', here 0 to " +
                       std::to_string(std::max<Eigen::Index>(num_nodes - 1, 0)));
          continue;
        }
        fe.beam_elements.push_back({static_cast<int>(a), static_cast<int>(b)});
      }
    }
  }
}

bool ModelReader::ModalVector(const Item& item, const Dimension& dimension, const FlexibleSpec& flex,
                              Eigen::VectorXd* value) {
  const Eigen::Index n = flex.num_modes;
  const Eigen::Index all = mode_source_count_;
  if (flex.mode_numbers.empty() || all == n) return r_.VectorOfSize(item, dimension, static_cast<int>(n), value);
  Eigen::VectorXd v;
  if (!r_.Vector(item, dimension, &v)) return false;
  if (v.size() == n) {
    *value = v;
    return true;
  }
  if (v.size() != all) {
    r_.Error(item, "expected " + std::to_string(n) + " values (the listed modes) or " + std::to_string(all) +
                       " (every mode-shape column), got " + std::to_string(v.size()),
             "give one value per listed mode, or one per mode-shape column");
    return false;
  }
  value->resize(n);
  for (Eigen::Index j = 0; j < n; ++j) (*value)(j) = v(flex.mode_numbers[static_cast<size_t>(j)] - 1);
  return true;
}

bool ModelReader::ModalMatrix(const Item& item, const Dimension& dimension, const FlexibleSpec& flex,
                              Eigen::MatrixXd* value) {
  const Eigen::Index n = flex.num_modes;
  const Eigen::Index all = mode_source_count_;
  const std::string why_nn = "N x N for N = " + std::to_string(n) + " modes";
  if (flex.mode_numbers.empty() || all == n) return r_.MatrixOfShape(item, dimension, n, n, why_nn, value);
  Eigen::MatrixXd m;
  std::string origin;
  if (!r_.Matrix(item, dimension, &m, &origin)) return false;
  if (m.rows() == n && m.cols() == n) {
    *value = m;
    return true;
  }
  if (!r_.CheckShape(item, m, all, all, origin,
                     "N x N for the " + std::to_string(n) + " listed modes, or " + std::to_string(all) + " x " +
                         std::to_string(all) + " for every mode-shape column"))
    return false;
  *value = ListedModes(m, flex.mode_numbers, true);
  return true;
}

BodyModes ModelReader::ModesOf(const BodyInfo& info) const {
  BodyModes modes;
  modes.num_modes = info.num_modes;
  modes.given = info.mode_source_count;
  const BodySpec& body = spec_.bodies[static_cast<size_t>(info.index)];
  if (body.flexible) modes.listed = body.flexible->mode_numbers;
  return modes;
}

BodyModesByName ModelReader::ModesOfBodies() const {
  BodyModesByName modes;
  for (const auto& [name, info] : body_info_)
    if (info.flexible) modes[name] = ModesOf(info);
  return modes;
}

void ModelReader::ReadStiffnessAndDamping(const MapFields& flex_fields, FlexibleSpec* flex) {
  const Eigen::Index n = flex->num_modes;
  const std::string why_nn = "N x N for N = " + std::to_string(n) + " modes";
  std::optional<Eigen::VectorXd> omega;  // rad/s, when the modes are normal modes
  bool from_frequencies = false;
  const Item* stiffness = flex_fields.Find("stiffness");
  if (stiffness == nullptr) {
    r_.Error(flex_fields.item(), "flexible body has no stiffness",
             "add 'stiffness: {frequencies_hz: [...]}' (or frequencies, diagonal, matrix)");
  } else {
    const MapFields f(&r_, *stiffness, {"frequencies_hz", "frequencies", "diagonal", "matrix"},
                      "stiffness");
    if (f.ok()) {
      if (f.keys().size() != 1) {
        r_.Error(*stiffness, "give exactly one of frequencies_hz, frequencies, diagonal, matrix");
      } else if (const Item* hz = f.Find("frequencies_hz")) {
        Eigen::VectorXd fr;
        if (ModalVector(*hz, kDimensionless, *flex, &fr)) {
          if (fr.minCoeff() < 0.0) {
            r_.Error(*hz, "frequencies must not be negative");
          } else {
            omega = kTwoPi * fr;
            from_frequencies = true;
          }
        }
      } else if (const Item* w = f.Find("frequencies")) {
        Eigen::VectorXd fr;
        if (ModalVector(*w, kAngularRate, *flex, &fr)) {
          if (fr.minCoeff() < 0.0) {
            r_.Error(*w, "frequencies must not be negative");
          } else {
            omega = fr;
            from_frequencies = true;
          }
        }
      } else if (const Item* d = f.Find("diagonal")) {
        Eigen::VectorXd k;
        if (ModalVector(*d, kDimensionless, *flex, &k)) {
          flex->stiffness = k.asDiagonal();
          if (k.minCoeff() >= 0.0) omega = k.cwiseSqrt();
        }
      } else if (const Item* m = f.Find("matrix")) {
        if (ModalMatrix(*m, kDimensionless, *flex, &flex->stiffness)) {
          const Eigen::MatrixXd& k = flex->stiffness;
          if (k.isDiagonal(0.0) && k.diagonal().minCoeff() >= 0.0) {
            omega = k.diagonal().cwiseSqrt();
          }
        }
      }
    }
    if (from_frequencies) flex->stiffness = omega->cwiseAbs2().asDiagonal();
  }

  bool from_ratios = false;
  if (const Item* damping = flex_fields.Find("damping")) {
    const MapFields f(&r_, *damping, {"ratios", "diagonal", "matrix"}, "damping");
    if (f.ok()) {
      if (f.keys().size() != 1) {
        r_.Error(*damping, "give exactly one of ratios, diagonal, matrix");
      } else if (const Item* ratios = f.Find("ratios")) {
        Eigen::VectorXd zeta;
        if (ModalVector(*ratios, kDimensionless, *flex, &zeta)) {
          if (zeta.minCoeff() < 0.0) {
            r_.Error(*ratios, "damping ratios must not be negative");
          } else if (!omega) {
            if (stiffness != nullptr) {
              r_.Error(*ratios, "damping ratios need the modal frequencies",
                       "give stiffness as frequencies_hz/frequencies/diagonal (normal modes), or "
                       "damping as a matrix");
            }
          } else {
            // Normal modes with unit modal mass: c_k = 2 zeta_k omega_k.
            flex->damping = (2.0 * zeta.cwiseProduct(*omega)).asDiagonal();
            from_ratios = true;
          }
        }
      } else if (const Item* d = f.Find("diagonal")) {
        Eigen::VectorXd c;
        if (ModalVector(*d, kDimensionless, *flex, &c)) flex->damping = c.asDiagonal();
      } else if (const Item* m = f.Find("matrix")) {
        ModalMatrix(*m, kDimensionless, *flex, &flex->damping);
      }
    }
  }

  // diag(omega^2) and diag(2 zeta omega) are the modal stiffness and damping only for
  // mass-normalised modes; warn if the modal mass says otherwise.
  if (from_frequencies || from_ratios) {
    Eigen::MatrixXd modal_mass;
    if (flex->source == FlexibleSpec::Source::kModalIntegrals) {
      modal_mass = flex->integrals.e;
    } else if (flex->fe.mass_matrix.rows() == flex->fe.mode_shapes.rows() &&
               flex->fe.mode_shapes.cols() == n) {
      modal_mass = flex->fe.mode_shapes.transpose() * flex->fe.mass_matrix * flex->fe.mode_shapes;
    }
    if (modal_mass.rows() == n && modal_mass.cols() == n &&
        (modal_mass - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff() > 1e-3) {
      r_.Warning(Item{{}, flex->loc, flex_fields.item().field},
                 "the modes are not mass-normalised (modal mass differs from identity by " +
                     std::to_string((modal_mass - Eigen::MatrixXd::Identity(n, n))
                                        .cwiseAbs()
                                        .maxCoeff()) +
                     "), but stiffness/damping were given as frequencies/ratios, which assume "
                     "unit modal mass",
                 "mass-normalise the modes, or give stiffness and damping as matrices");
    }
  }
}

void ModelReader::ReadGeometricStiffness(const Item& item, FlexibleSpec* flex) {
  std::vector<std::string> allowed = {"from_fe"};
  for (const char* c : kGeometricLoadCases) allowed.push_back(c);
  const MapFields f(&r_, item, allowed, "geometric_stiffness");
  if (!f.ok()) return;
  GeometricStiffnessSpec& g = flex->geometric_stiffness;
  g.present = true;
  bool from_fe = false;
  if (const Item* v = f.Find("from_fe")) r_.Boolean(*v, &from_fe);
  const bool any_case = f.keys().size() > (f.Has("from_fe") ? 1u : 0u);
  if (from_fe) {
    if (any_case) {
      r_.Error(item, "give either from_fe: true or the load-case matrices, not both");
    }
    if (flex->source != FlexibleSpec::Source::kFiniteElement) {
      r_.Error(*f.Find("from_fe"), "from_fe needs a finite_element body",
               "give the load-case matrices W_xx ... wdot_z instead");
    } else if (flex->fe.beam_elements.empty()) {
      r_.Error(*f.Find("from_fe"), "from_fe needs beam_elements in finite_element",
               "add 'beam_elements: [[0, 1], ...]'");
    }
    g.from_fe = true;
    return;
  }
  if (!any_case) {
    r_.Error(item, "geometric_stiffness has neither from_fe: true nor any load-case matrix",
             "give from_fe: true or some of " + ListWords({allowed.begin() + 1, allowed.end()}));
    return;
  }
  const Eigen::Index n = flex->num_modes;
  g.cases.assign(kGeometricLoadCases.size(), Eigen::MatrixXd::Zero(n, n));
  for (size_t c = 0; c < kGeometricLoadCases.size(); ++c) {
    // N x N, or every mode's with a modes list (the listed rows/columns taken)
    if (const Item* m = f.Find(kGeometricLoadCases[c])) ModalMatrix(*m, kDimensionless, *flex, &g.cases[c]);
  }
}

// ---------------------------------------------------------------------------------------------
// hinges:

void ModelReader::ReadHinge(const Item& raw_item, size_t index, HingeSpec* hinge) {
  Item item = raw_item;
  hinge->loc = item.loc;
  for (CoordinateSpec& c : hinge->coordinates) c.loc = item.loc;
  if (!item.node.IsMap()) {
    r_.Error(item, "expected a hinge (a map with name, p, q, ...), got " + DescribeNode(item.node));
    return;
  }
  const YAML::Node name_node = static_cast<const YAML::Node&>(item.node)["name"];
  if (name_node.IsDefined() && name_node.IsScalar() && IsValidName(name_node.Scalar())) {
    item.field = "hinges[" + name_node.Scalar() + "]";
  }
  const MapFields f(&r_, item,
                    {"name", "p", "q", "sequence", "type", "axis", "coordinates",
                     "initial_attitude", "initial_rates"},
                    "a hinge");
  if (!f.ok()) return;
  if (const Item* name = f.Find("name")) {
    if (r_.String(*name, &hinge->name)) {
      if (!IsValidName(hinge->name)) {
        r_.Error(*name, "hinge name " + Quote(hinge->name) + " is not a valid name",
                 "use letters, digits, '_' and '-', starting with a letter or '_'");
      } else if (auto [it, inserted] = hinge_lines_.emplace(hinge->name, name->loc.line);
                 !inserted) {
        r_.Error(*name,
                 "duplicate hinge name " + Quote(hinge->name) + " (first used at line " +
                     std::to_string(it->second) + ")",
                 "give every hinge a different name");
      }
    }
  } else {
    r_.Error(item, "hinge has no name", "add 'name: <hinge name>'");
  }
  for (const char* which : {"p", "q"}) {
    HingePointSpec* point = which[0] == 'p' ? &hinge->p : &hinge->q;
    point->loc = item.loc;
    if (const Item* v = f.Find(which)) {
      ReadHingePoint(*v, point);
    } else {
      r_.Error(item, std::string("hinge has no point '") + which + "'",
               std::string("add '") + which + ": {body: <name>, position: [x, y, z]}'");
    }
  }
  if (!hinge->p.body.empty() && hinge->p.body == hinge->q.body) {
    r_.Error(*f.Find("q"), "hinge joins body " + Quote(hinge->q.body) + " to itself",
             "p and q must be on different bodies");
  }
  if (index == 0 && f.Find("p") != nullptr && f.Find("q") != nullptr) {
    // CR-144020: hinge 1 joins the inertial frame to body 1.
    if (!hinge->p.body.empty() && hinge->p.body != kInertialBodyName) {
      r_.Error(hinge->p.loc, item.field + ".p.body",
               "the first hinge must have p on 'inertial', got " + Quote(hinge->p.body),
               "list the hinge that joins the ground to the first body first");
    }
    if (!spec_.bodies.empty() && !hinge->q.body.empty() &&
        hinge->q.body != spec_.bodies[0].name && hinge->q.body != kInertialBodyName) {
      r_.Error(hinge->q.loc, item.field + ".q.body",
               "the first hinge must have q on the first body " + Quote(spec_.bodies[0].name) +
                   ", got " + Quote(hinge->q.body),
               "list the body attached to the ground first");
    }
  }
  if (const Item* s = f.Find("sequence")) r_.Sequence(*s, &hinge->sequence);
  std::array<CoordinateSpec, 6> coordinates = hinge->coordinates;
  ExpandJointType(f, *hinge, &coordinates);
  if (const Item* coords = f.Find("coordinates")) {
    std::vector<std::string> names(kHingeCoordinateNames.begin(), kHingeCoordinateNames.end());
    const MapFields fc(&r_, *coords, names, "coordinates");
    for (int i = 0; i < 6; ++i) {
      if (const Item* c = fc.Find(kHingeCoordinateNames[i])) ReadCoordinate(*c, i, &coordinates[i]);
    }
  }
  hinge->coordinates = coordinates;
  ReadInitialAttitude(f, hinge);
}

// initial_attitude: {quaternion: [w, x, y, z]} or a rotation as for misalignment (matrix, or
// sequence + angles); initial_rates: [w_x, w_y, w_z] along Q. They replace the theta values.
void ModelReader::ReadInitialAttitude(const MapFields& f, HingeSpec* hinge) {
  auto given_thetas = [&](bool rates) {
    for (int i = 0; i < 3; ++i)
      if ((rates ? hinge->coordinates[i].rate : hinge->coordinates[i].initial) != 0.0) return true;
    return false;
  };
  if (const Item* a = f.Find("initial_attitude")) {
    const YAML::Node& node = a->node;
    Eigen::Vector4d q;
    bool ok = false;
    if (node.IsMap() && node["quaternion"]) {
      if (node.size() != 1) {
        r_.Error(*a, "give either quaternion or a rotation (matrix, or sequence and angles), not both");
      } else {
        const Item qi = r_.Child(node["quaternion"], a->field + ".quaternion");
        if (r_.FixedVector(qi, kDimensionless, 4, q.data())) {
          if (std::abs(q.norm() - 1.0) > 1e-6) {
            r_.Error(qi, "quaternion [w, x, y, z] has norm " + FormatNumber(q.norm()) +
                             ", not 1", "give a unit quaternion (to 1e-6; it is normalized)");
          } else {
            q.normalize();
            ok = true;
          }
        }
      }
    } else {
      Eigen::Matrix3d R_PQ;
      if (r_.Rotation(*a, "initial_attitude", &R_PQ)) {
        const Eigen::Quaterniond qe(R_PQ);
        q << qe.w(), qe.x(), qe.y(), qe.z();
        ok = true;
      }
    }
    if (ok && given_thetas(false)) {
      r_.Error(*a, "initial_attitude and theta initial values both given",
               "give the attitude once: initial_attitude, or theta1..3 initial");
    } else if (ok) {
      hinge->initial_quaternion = q;
    }
  }
  if (const Item* w = f.Find("initial_rates")) {
    Eigen::Vector3d w_PQ_Q;
    if (r_.FixedVector(*w, kAngularRate, 3, w_PQ_Q.data())) {
      if (given_thetas(true)) {
        r_.Error(*w, "initial_rates and theta rates both given",
                 "give the rates once: initial_rates (w_PQ along Q), or theta1..3 rate");
      } else {
        hinge->initial_rates_Q = w_PQ_Q;
      }
    }
  }
}

bool ModelReader::ExpandJointType(const MapFields& f, const HingeSpec& hinge,
                                  std::array<CoordinateSpec, 6>* coordinates) {
  const Item* type = f.Find("type");
  const Item* axis_item = f.Find("axis");
  if (type == nullptr) {
    if (axis_item != nullptr) {
      r_.Error(*axis_item, "axis is used only with type: revolute, prismatic or cylindrical");
    }
    return true;
  }
  std::string kind;
  if (!r_.Choice(*type, {"revolute", "prismatic", "cylindrical", "spherical", "free", "fixed"},
                 &kind)) {
    return false;
  }
  const bool needs_axis = kind == "revolute" || kind == "prismatic" || kind == "cylindrical";
  int axis = 0;
  if (needs_axis) {
    if (axis_item == nullptr) {
      r_.Error(*type, "type " + kind + " needs an axis", "add 'axis: 1', 2 or 3 (x, y, z of P)");
      return false;
    }
    if (!r_.Integer(*axis_item, &axis)) return false;
    if (axis < 1 || axis > 3) {
      r_.Error(*axis_item, "axis must be 1, 2 or 3 (x, y, z of the P triad), got " +
                               std::to_string(axis));
      return false;
    }
  } else if (axis_item != nullptr) {
    r_.Error(*axis_item, "axis is not used by type " + kind,
             "remove it; axis goes with revolute, prismatic or cylindrical");
  }
  auto set_free = [&](int i) {
    (*coordinates)[i].mode = CoordinateMode::kFree;
    (*coordinates)[i].loc = type->loc;
  };
  for (CoordinateSpec& c : *coordinates) {
    c.mode = CoordinateMode::kLocked;
    c.loc = type->loc;
  }
  if (kind == "spherical" || kind == "free") {
    for (int i = 0; i < 3; ++i) set_free(i);
  }
  if (kind == "free") {
    for (int i = 3; i < 6; ++i) set_free(i);
  }
  if (kind == "revolute" || kind == "cylindrical") {
    // The rotation about P axis `axis` is the first angle of the sequence about that axis; with
    // the other two angles locked at 0, R_PQ is the elementary rotation about it.
    const std::array<int, 3> axes = kinematics::SequenceAxes(hinge.sequence);
    int angle = -1;
    for (int i = 0; i < 3 && angle < 0; ++i) if (axes[i] == axis - 1) angle = i;
    if (angle < 0) {
      r_.Error(*axis_item,
               "Euler sequence " + kinematics::ToString(hinge.sequence) +
                   " has no rotation about axis " + std::to_string(axis),
               "use a sequence that contains axis " + std::to_string(axis) + ", e.g. 123");
      return false;
    }
    set_free(angle);
  }
  if (kind == "prismatic" || kind == "cylindrical") set_free(3 + axis - 1);
  return true;
}

void ModelReader::ReadHingePoint(const Item& item, HingePointSpec* point) {
  point->loc = item.loc;
  const MapFields f(&r_, item,
                    {"body", "position", "misalignment", "modal_translation", "modal_rotation",
                     "fe_node"},
                    "a hinge point");
  if (!f.ok()) return;
  const BodyInfo* info = nullptr;
  bool body_known = false;
  if (const Item* body = f.Find("body")) {
    if (r_.String(*body, &point->body)) {
      if (point->body == kInertialBodyName) {
        body_known = true;
      } else if ((info = FindBody(point->body)) != nullptr) {
        body_known = true;
      } else {
        std::vector<std::string> candidates = body_names_;
        candidates.push_back(kInertialBodyName);
        const std::string guess = ClosestMatch(point->body, candidates);
        r_.Error(*body, "unknown body " + Quote(point->body),
                 guess.empty() ? "known bodies: " + ListWords(candidates)
                               : "did you mean '" + guess + "'?");
      }
    }
  } else {
    r_.Error(item, "hinge point has no body", "add 'body: <body name>' or 'body: inertial'");
  }
  const Item* position = f.Find("position");
  if (position != nullptr) r_.Vector3(*position, kLength, &point->position_B);
  if (const Item* m = f.Find("misalignment")) ReadMisalignment(*m, &point->R_BP0);

  const Item* translation = f.Find("modal_translation");
  const Item* rotation = f.Find("modal_rotation");
  const Item* fe_node = f.Find("fe_node");
  const bool flexible = info != nullptr && info->flexible;
  if (!body_known) return;
  if (!flexible) {
    for (const Item* v : {translation, rotation, fe_node}) {
      if (v == nullptr) continue;
      r_.Error(*v, "body " + Quote(point->body) + " is not flexible",
               "modal_translation, modal_rotation and fe_node belong to points on flexible bodies");
    }
    return;
  }
  const Eigen::Index n = info->num_modes;
  if (n <= 0) return;  // the body's modes could not be read; reported there
  if (fe_node != nullptr) {
    if (!info->finite_element) {
      r_.Error(*fe_node, "fe_node needs a finite_element body; " + Quote(point->body) +
                             " is given by modal_integrals",
               "give modal_translation and modal_rotation instead");
      return;
    }
    if (translation != nullptr || rotation != nullptr) {
      r_.Error(*fe_node, "give either fe_node or modal_translation/modal_rotation, not both",
               "fe_node takes h and sigma from the mode-shape rows of that node");
      return;
    }
    if (!r_.Integer(*fe_node, &point->fe_node)) return;
    if (point->fe_node < 0 || point->fe_node >= info->num_nodes) {
      r_.Error(*fe_node, "fe_node " + std::to_string(point->fe_node) + " is not a node of " +
                             Quote(point->body) + " (0 to " +
                             std::to_string(info->num_nodes - 1) + ")",
               "node indices are 0-based rows of 'nodes'");
      point->fe_node = -1;
      return;
    }
    const FiniteElementSpec& fe = spec_.bodies[info->index].flexible->fe;
    if (fe.mode_shapes.rows() == 6 * info->num_nodes && fe.mode_shapes.cols() == n) {
      point->modal_translation = fe.mode_shapes.middleRows(6 * point->fe_node, 3);
      point->modal_rotation = fe.mode_shapes.middleRows(6 * point->fe_node + 3, 3);
    }
    if (position == nullptr) point->position_B = fe.node_positions_B.row(point->fe_node).transpose();
    return;
  }
  point->modal_translation = Eigen::MatrixXd::Zero(3, n);
  point->modal_rotation = Eigen::MatrixXd::Zero(3, n);
  // With a modes list: 3 x N for the listed modes, or 3 x every mode (the listed columns taken),
  // as the body's own per-mode entries (docs/model-format.md "modes").
  const BodyModes modes = ModesOf(*info);
  if (translation != nullptr) r_.ModalColumns(*translation, point->body, modes, &point->modal_translation);
  if (rotation != nullptr) r_.ModalColumns(*rotation, point->body, modes, &point->modal_rotation);
}

void ModelReader::ReadMisalignment(const Item& item, Eigen::Matrix3d* R_BP0) {
  r_.Rotation(item, "misalignment", R_BP0);  // core/io/yaml_section.cc
}

void ModelReader::ReadCoordinate(const Item& item, int i, CoordinateSpec* coordinate) {
  coordinate->loc = item.loc;
  const MapFields f(&r_, item,
                    {"mode", "initial", "rate", "spring", "prescribed", "command",
                     "servo_time_constant", "rate_limit", "acceleration_limit", "actuator"},
                    std::string("coordinate ") + kHingeCoordinateNames[i]);
  if (!f.ok()) return;
  const Dimension dim = CoordinateDimension(i);
  const Item* mode = f.Find("mode");
  const Item* prescribed = f.Find("prescribed");
  const Item* any_command_key = nullptr;  // the first key of a commanded coordinate, if any
  std::string command_key;
  for (const char* key : {"command", "servo_time_constant", "rate_limit", "acceleration_limit"}) {
    if (any_command_key == nullptr && (any_command_key = f.Find(key)) != nullptr) command_key = key;
  }
  if (mode != nullptr) {
    std::string m;
    if (r_.Choice(*mode, {"free", "locked", "prescribed", "commanded"}, &m)) {
      coordinate->mode = m == "free"         ? CoordinateMode::kFree
                         : m == "locked"     ? CoordinateMode::kLocked
                         : m == "prescribed" ? CoordinateMode::kPrescribed
                                             : CoordinateMode::kCommanded;
    }
  } else if (prescribed != nullptr) {
    coordinate->mode = CoordinateMode::kPrescribed;
  } else if (any_command_key != nullptr) {
    coordinate->mode = CoordinateMode::kCommanded;
  }
  if (coordinate->mode == CoordinateMode::kCommanded) {
    ReadCommanded(f, item, i, &coordinate->commanded);
  } else if (any_command_key != nullptr) {
    r_.Error(*any_command_key,
             "'" + command_key + "' belongs to a commanded coordinate but mode is not commanded",
             "set 'mode: commanded' or remove command, servo_time_constant, rate_limit and "
             "acceleration_limit");
  }
  const Item* initial = f.Find("initial");
  const Item* rate = f.Find("rate");
  if (initial != nullptr) r_.Quantity(*initial, dim, &coordinate->initial);
  if (rate != nullptr) r_.Quantity(*rate, dim / kTime, &coordinate->rate);
  if (coordinate->mode == CoordinateMode::kPrescribed) {
    for (const Item* v : {initial, rate}) {
      if (v == nullptr) continue;
      r_.Error(*v, "a prescribed coordinate takes its value and rate from 'prescribed'",
               "remove initial/rate, or set value0 in 'prescribed'");
    }
    coordinate->initial = 0.0;
    coordinate->rate = 0.0;
    if (prescribed == nullptr) {
      r_.Error(item, "mode is prescribed but there is no 'prescribed' function",
               "add 'prescribed: {type: constant_rate, rate: ...}'");
    } else {
      ReadPrescribed(*prescribed, i, &coordinate->prescribed);
    }
  } else if (prescribed != nullptr) {
    r_.Error(*prescribed, "'prescribed' is given but mode is not prescribed",
             "set 'mode: prescribed' or remove the 'prescribed' section");
  }
  if (coordinate->mode == CoordinateMode::kLocked && rate != nullptr && coordinate->rate != 0.0) {
    r_.Warning(*rate, "rate is ignored for a locked coordinate", "set 'mode: free' to use it");
  }
  if (const Item* actuator = f.Find("actuator")) ReadActuator(*actuator, i, &coordinate->actuator);
  if (const Item* spring = f.Find("spring")) {
    ReadSpring(*spring, i, &coordinate->spring);
    if (coordinate->mode != CoordinateMode::kFree) {
      r_.Warning(*spring, "the spring acts only on a free coordinate and is ignored here",
                 "set 'mode: free' to use it");
    }
  }
}

void ModelReader::ReadCommanded(const MapFields& f, const Item& item, int i,
                                CommandedSpec* commanded) {
  commanded->loc = item.loc;
  const Dimension dim = CoordinateDimension(i);
  if (const Item* command = f.Find("command")) {
    std::string kind;
    if (r_.Choice(*command, {"rate", "acceleration"}, &kind))
      commanded->kind = kind == "rate" ? CommandedSpec::Kind::kRate
                                       : CommandedSpec::Kind::kAcceleration;
  }
  const bool rate_servo = commanded->kind == CommandedSpec::Kind::kRate;
  const Item* tau = f.Find("servo_time_constant");
  if (tau != nullptr && r_.Quantity(*tau, kTime, &commanded->servo_time_constant) &&
      !(commanded->servo_time_constant > 0.0)) {
    r_.Error(*tau, "servo_time_constant must be positive",
             "the rate follows the command as (command - rate) / servo_time_constant, e.g. 0.05 s");
  }
  const Item* rate_limit = f.Find("rate_limit");
  const Item* accel_limit = f.Find("acceleration_limit");
  if (rate_limit != nullptr && r_.Quantity(*rate_limit, dim / kTime, &commanded->rate_limit) &&
      !(commanded->rate_limit > 0.0)) {
    r_.Error(*rate_limit, "rate_limit must be positive", "leave it out for no limit");
  }
  if (accel_limit != nullptr &&
      r_.Quantity(*accel_limit, dim / kTime.Pow(2), &commanded->acceleration_limit) &&
      !(commanded->acceleration_limit > 0.0)) {
    r_.Error(*accel_limit, "acceleration_limit must be positive", "leave it out for no limit");
  }
  if (tau == nullptr && rate_servo) {
    r_.Error(item, "a rate-commanded coordinate needs servo_time_constant",
             "add e.g. 'servo_time_constant: 0.05 s': the rate follows the command "
             "hinge.<hinge>.<coordinate>.rate as a first-order lag; or 'command: acceleration'");
  } else if (tau == nullptr && rate_limit != nullptr) {
    r_.Error(*rate_limit, "rate_limit with 'command: acceleration' needs servo_time_constant",
             "add e.g. 'servo_time_constant: 0.05 s': the time constant with which the rate "
             "approaches its limit");
  } else if (tau != nullptr && !rate_servo && rate_limit == nullptr) {
    r_.Warning(*tau, "servo_time_constant is used only with a rate_limit when 'command: "
               "acceleration'", "remove it, or add a rate_limit");
  }
}

// The torque (theta) or force (x, y, z) actuator of a free coordinate (docs/model-format.md
// "Hinge actuators"): saturation and slew rate of the controller command
// hinge.<h>.<coord>.torque / .force.
void ModelReader::ReadActuator(const Item& item, int i, ActuatorSpec* actuator) {
  actuator->loc = item.loc;
  actuator->present = true;
  const bool angle = IsAngleCoordinate(i);
  const char* max_key = angle ? "max_torque" : "max_force";
  const MapFields f(&r_, item, {max_key, "slew_rate", "time_constant"},
                    std::string("actuator (") + (angle ? "torque" : "force") + " on " +
                        kHingeCoordinateNames[i] + ")");
  if (!f.ok()) return;
  const Dimension force = GeneralizedForceDimension(i);
  if (const Item* max = f.Find(max_key)) {
    if (r_.Quantity(*max, force, &actuator->max) && !(actuator->max > 0.0))
      r_.Error(*max, std::string(max_key) + " must be positive", "leave it out for no limit");
  }
  const Item* slew = f.Find("slew_rate");
  if (slew != nullptr && r_.Quantity(*slew, force / kTime, &actuator->slew_rate) &&
      !(actuator->slew_rate > 0.0))
    r_.Error(*slew, "slew_rate must be positive", "leave it out for no rate limit");
  if (const Item* tau = f.Find("time_constant")) {
    if (r_.Quantity(*tau, kTime, &actuator->time_constant) && !(actuator->time_constant > 0.0))
      r_.Error(*tau, "time_constant must be positive",
               "the applied torque tracks the command with this time constant, e.g. 10 ms");
    else if (slew == nullptr)
      r_.Warning(*tau, "time_constant is used only with a slew_rate", "remove it, or add a slew_rate");
  }
}

void ModelReader::ReadSpring(const Item& item, int i, SpringSpec* spring) {
  spring->loc = item.loc;
  spring->present = true;
  const MapFields f(&r_, item, {"stiffness", "damping", "neutral", "table", "damping_table"},
                    "spring");
  if (!f.ok()) return;
  const bool angle = IsAngleCoordinate(i);
  const Item* stiffness = f.Find("stiffness");
  const Item* table = f.Find("table");
  const Item* neutral = f.Find("neutral");
  if (stiffness != nullptr && table != nullptr) {
    r_.Error(*table, "give either stiffness (linear spring) or table (nonlinear), not both");
  }
  if (neutral != nullptr && table != nullptr) {
    r_.Error(*neutral, "neutral is not used with a table",
             "the table gives the restoring force as a function of the coordinate itself");
  }
  if (stiffness != nullptr) {
    if (r_.Quantity(*stiffness, angle ? kRotationalStiffness : kTranslationalStiffness,
                    &spring->stiffness) &&
        spring->stiffness < 0.0) {
      r_.Warning(*stiffness, "negative spring stiffness destabilises the coordinate");
    }
  }
  if (const Item* damping = f.Find("damping")) {
    if (r_.Quantity(*damping, angle ? kRotationalDamping : kTranslationalDamping,
                    &spring->damping) &&
        spring->damping < 0.0) {
      r_.Warning(*damping, "negative damping adds energy");
    }
  }
  if (neutral != nullptr) r_.Quantity(*neutral, CoordinateDimension(i), &spring->neutral);
  if (const Item* dt = f.Find("damping_table")) {  // nonlinear damper: force at the rate
    if (f.Find("damping") != nullptr)
      r_.Error(*dt, "give either damping (linear) or damping_table (nonlinear), not both");
    r_.Table(*dt, angle ? kAngularRate : kVelocity, GeneralizedForceDimension(i),
             std::string(kHingeCoordinateNames[i]) + "_dot", &spring->damping_table_rate,
             &spring->damping_table_force);
  }
  if (table != nullptr) {
    r_.Table(*table, CoordinateDimension(i), GeneralizedForceDimension(i),
             kHingeCoordinateNames[i], &spring->table_x, &spring->table_force);
  }
  if (f.keys().empty()) {
    r_.Warning(item, "empty spring has no effect", "give stiffness or table, and damping");
  }
}

void ModelReader::ReadPrescribed(const Item& item, int i, TimeFunctionSpec* function) {
  function->loc = item.loc;
  const std::vector<std::string> all = {"type",  "value0",    "rate",       "coefficients",
                                        "offset", "amplitude", "frequency",  "phase",
                                        "final_rate", "duration", "table", "after_end"};
  const MapFields f(&r_, item, all, "prescribed");
  if (!f.ok()) return;
  const Item* type = f.Find("type");
  if (type == nullptr) {
    r_.Error(item, "prescribed motion has no type",
             "add 'type:' constant_rate, polynomial, sinusoid, spin_up or table");
    return;
  }
  std::string kind;
  if (!r_.Choice(*type, {"constant_rate", "polynomial", "sinusoid", "spin_up", "table"}, &kind)) {
    return;
  }
  std::vector<std::string> keys;
  if (kind == "constant_rate") {
    function->kind = TimeFunctionSpec::Kind::kConstantRate;
    keys = {"value0", "rate"};
  } else if (kind == "polynomial") {
    function->kind = TimeFunctionSpec::Kind::kPolynomial;
    keys = {"coefficients"};
  } else if (kind == "sinusoid") {
    function->kind = TimeFunctionSpec::Kind::kSinusoid;
    keys = {"offset", "amplitude", "frequency", "phase"};
  } else if (kind == "spin_up") {
    function->kind = TimeFunctionSpec::Kind::kSpinUp;
    keys = {"value0", "final_rate", "duration"};
  } else {
    function->kind = TimeFunctionSpec::Kind::kTable;
    keys = {"table", "after_end"};
  }
  for (const std::string& key : f.keys()) {
    if (key == "type" || std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    r_.Error(*f.Find(key), "key '" + key + "' is not used by prescribed type " + kind,
             "keys of " + kind + ": " + ListWords(keys));
  }
  const Dimension dim = CoordinateDimension(i);
  auto quantity = [&](const char* key, const Dimension& d, double* value) {
    if (const Item* v = f.Find(key)) return r_.Quantity(*v, d, value);
    return false;
  };
  switch (function->kind) {
    case TimeFunctionSpec::Kind::kConstantRate:
      quantity("value0", dim, &function->value0);
      quantity("rate", dim / kTime, &function->rate);
      break;
    case TimeFunctionSpec::Kind::kPolynomial: {
      const Item* c = f.Find("coefficients");
      if (c == nullptr) {
        r_.Error(item, "polynomial has no coefficients", "add 'coefficients: [c0, c1, ...]'");
        break;
      }
      if (!c->node.IsSequence() || c->node.size() == 0) {
        r_.Error(*c, "expected a non-empty list of coefficients, got " + DescribeNode(c->node),
                 "write [c0, c1, c2, ...] for c0 + c1 t + c2 t^2 + ...");
        break;
      }
      // Coefficient k has the unit of the coordinate divided by s^k.
      for (size_t k = 0; k < c->node.size(); ++k) {
        double value = 0.0;
        r_.Quantity(r_.Child(c->node[k], c->field + "[" + std::to_string(k) + "]"),
                    dim / kTime.Pow(static_cast<int>(k)), &value);
        function->coefficients.push_back(value);
      }
      break;
    }
    case TimeFunctionSpec::Kind::kSinusoid:
      quantity("offset", dim, &function->offset);
      quantity("amplitude", dim, &function->amplitude);
      quantity("frequency", kAngularRate, &function->frequency);
      quantity("phase", kAngle, &function->phase);
      if (!f.Has("amplitude") || !f.Has("frequency")) {
        r_.Error(item, "sinusoid needs amplitude and frequency",
                 "value = offset + amplitude * sin(frequency * t + phase)");
      }
      break;
    case TimeFunctionSpec::Kind::kSpinUp:
      quantity("value0", dim, &function->value0);
      quantity("final_rate", dim / kTime, &function->final_rate);
      if (const Item* d = f.Find("duration")) {
        if (r_.Quantity(*d, kTime, &function->duration) && !(function->duration > 0.0)) {
          r_.Error(*d, "duration must be positive", "give the spin-up time in s");
        }
      } else {
        r_.Error(item, "spin_up needs duration", "add 'duration: <s>'");
      }
      if (!f.Has("final_rate")) r_.Error(item, "spin_up needs final_rate", "add 'final_rate:'");
      break;
    case TimeFunctionSpec::Kind::kTable:
      if (const Item* t = f.Find("table")) {
        r_.Table(*t, kTime, dim, "t", &function->table_time, &function->table_value);
      } else {
        r_.Error(item, "table motion has no table", "add 'table: [[t0, value0], [t1, value1], ...]'");
      }
      if (const Item* a = f.Find("after_end")) {
        std::string choice;
        if (r_.Choice(*a, {"hold_value", "hold_rate", "error"}, &choice)) {
          using AfterEnd = TimeFunctionSpec::AfterEnd;
          function->after_end = choice == "hold_value" ? AfterEnd::kHoldValue
                                : choice == "hold_rate" ? AfterEnd::kHoldRate
                                                        : AfterEnd::kError;
        }
      }
      break;
  }
}

// ---------------------------------------------------------------------------------------------
// Writer

bool IsDiagonal(const Eigen::MatrixXd& m) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (i != j && m(i, j) != 0.0) return false;
  return m.rows() == m.cols();
}

// Large matrices written to side files by WriteModelFile (YAML is slow and memory-hungry for
// hundreds of thousands of scalars; a plain text side file reads ~50 times faster).
struct SideFiles {
  std::string stem;         // model file name without extension
  Eigen::Index limit = 0;   // matrices with more entries than this go to side files
  std::vector<std::pair<std::string, std::string>> files;  // (file name, text)
};

std::string MatrixText(const Eigen::MatrixXd& m, const std::string& what) {
  std::string text = "# " + what + " (" + std::to_string(m.rows()) + " x " +
                     std::to_string(m.cols()) + "), SI, written by FlexDyn\n";
  text.reserve(text.size() + static_cast<size_t>(m.size()) * 12);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (j > 0) text += ' ';
      text += FormatNumber(m(i, j));
    }
    text += '\n';
  }
  return text;
}

// Emits `m` inline, or as {file: <stem>.<name>.txt} when it is large and side files are enabled.
void EmitLargeMatrix(YAML::Emitter& out, const Eigen::MatrixXd& m, const std::string& name,
                     SideFiles* side) {
  if (side == nullptr || m.size() <= side->limit) {
    EmitMatrix(out, m);
    return;
  }
  const std::string file = side->stem + "." + name + ".txt";
  side->files.emplace_back(file, MatrixText(m, name));
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "file" << YAML::Value << file
      << YAML::EndMap;
}

void EmitModalMatrix(YAML::Emitter& out, const char* key, const Eigen::MatrixXd& m,
                     const std::string& name, SideFiles* side) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  if (IsDiagonal(m)) {
    out << YAML::Key << "diagonal" << YAML::Value;
    EmitVector(out, m.diagonal());
  } else {
    out << YAML::Key << "matrix" << YAML::Value;
    EmitLargeMatrix(out, m, name + "." + key, side);
  }
  out << YAML::EndMap;
}

// A list of 3 x 3 blocks inline, or stacked (3 count x 3) in a side file.
void EmitMatrix3List(YAML::Emitter& out, const std::vector<Eigen::Matrix3d>& list,
                     const std::string& name, SideFiles* side) {
  if (side != nullptr && static_cast<Eigen::Index>(9 * list.size()) > side->limit) {
    Eigen::MatrixXd stacked(3 * static_cast<Eigen::Index>(list.size()), 3);
    for (size_t k = 0; k < list.size(); ++k) stacked.block<3, 3>(3 * k, 0) = list[k];
    EmitLargeMatrix(out, stacked, name, side);
    return;
  }
  out << YAML::BeginSeq;
  for (const Eigen::Matrix3d& m : list) EmitMatrix(out, m);
  out << YAML::EndSeq;
}

// mesh_path: how a mesh path of the spec is written (rebased to the file being written).
void EmitBody(YAML::Emitter& out, const BodySpec& body, SideFiles* side,
              const std::function<std::string(const std::string&)>& mesh_path) {
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << body.name;
  const bool fe =
      body.flexible && body.flexible->source == FlexibleSpec::Source::kFiniteElement;
  if (body.mass_properties_given || !fe) {
    EmitNumber(out, "mass", body.mass);
    out << YAML::Key << "first_moment" << YAML::Value;
    EmitVector(out, body.first_moment_B);
    const Eigen::Matrix3d& J = body.inertia_B;
    out << YAML::Key << "inertia" << YAML::Value;
    if (J == J.transpose()) {
      out << YAML::Flow << YAML::BeginMap;
      EmitNumber(out, "xx", J(0, 0));
      EmitNumber(out, "yy", J(1, 1));
      EmitNumber(out, "zz", J(2, 2));
      EmitNumber(out, "xy", J(0, 1));
      EmitNumber(out, "xz", J(0, 2));
      EmitNumber(out, "yz", J(1, 2));
      out << YAML::EndMap;
    } else {
      EmitMatrix(out, J);
    }
  }
  if (body.flexible) {
    const FlexibleSpec& flex = *body.flexible;
    out << YAML::Key << "flexible" << YAML::Value << YAML::BeginMap;
    if (!flex.mode_numbers.empty() && static_cast<int>(flex.mode_numbers.size()) == flex.num_modes) {
      // the chosen columns; the matrices below hold just those modes (the reader accepts both)
      out << YAML::Key << "modes" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (int k : flex.mode_numbers) out << k;
      out << YAML::EndSeq;
    } else {
      out << YAML::Key << "modes" << YAML::Value << flex.num_modes;
    }
    if (!fe) {
      const ModalIntegralsSpec& mi = flex.integrals;
      out << YAML::Key << "modal_integrals" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "a" << YAML::Value;
      EmitMatrix(out, mi.a);
      out << YAML::Key << "e" << YAML::Value;
      EmitMatrix(out, mi.e);
      out << YAML::Key << "d0" << YAML::Value;
      EmitMatrix(out, mi.d0);
      out << YAML::Key << "b" << YAML::Value;
      EmitMatrix3List(out, mi.b, body.name + ".b", side);
      out << YAML::Key << "c" << YAML::Value;
      EmitMatrix3List(out, mi.c, body.name + ".c", side);
      out << YAML::EndMap;
    } else {
      const FiniteElementSpec& e = flex.fe;
      out << YAML::Key << "finite_element" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "nodes" << YAML::Value;
      EmitLargeMatrix(out, e.node_positions_B, body.name + ".nodes", side);
      out << YAML::Key << "mass_matrix" << YAML::Value;
      EmitLargeMatrix(out, e.mass_matrix, body.name + ".mass_matrix", side);
      out << YAML::Key << "mode_shapes" << YAML::Value;
      EmitLargeMatrix(out, e.mode_shapes, body.name + ".mode_shapes", side);
      out << YAML::Key << "dof_order" << YAML::Value << "node";
      if (!e.beam_elements.empty()) {
        out << YAML::Key << "beam_elements" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const std::array<int, 2>& b : e.beam_elements) {
          out << YAML::Flow << YAML::BeginSeq << b[0] << b[1] << YAML::EndSeq;
        }
        out << YAML::EndSeq;
      }
      out << YAML::Key << "root_node" << YAML::Value << e.root_node;
      out << YAML::EndMap;
    }
    EmitModalMatrix(out, "stiffness", flex.stiffness, body.name, side);
    EmitModalMatrix(out, "damping", flex.damping, body.name, side);
    const GeometricStiffnessSpec& g = flex.geometric_stiffness;
    if (g.present) {
      out << YAML::Key << "geometric_stiffness" << YAML::Value << YAML::BeginMap;
      if (g.from_fe) {
        out << YAML::Key << "from_fe" << YAML::Value << true;
      } else {
        bool any_nonzero = false;
        for (const Eigen::MatrixXd& m : g.cases) any_nonzero = any_nonzero || !m.isZero(0.0);
        for (size_t c = 0; c < g.cases.size() && c < kGeometricLoadCases.size(); ++c) {
          if (any_nonzero && g.cases[c].isZero(0.0)) continue;
          out << YAML::Key << kGeometricLoadCases[c] << YAML::Value;
          EmitLargeMatrix(out, g.cases[c], body.name + ".geometric_" + kGeometricLoadCases[c],
                          side);
        }
      }
      out << YAML::EndMap;
    }
    if (!flex.xi0.isZero(0.0) || !flex.xi_dot0.isZero(0.0)) {
      out << YAML::Key << "initial" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "xi" << YAML::Value;
      EmitVector(out, flex.xi0);
      out << YAML::Key << "xi_dot" << YAML::Value;
      EmitVector(out, flex.xi_dot0);
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  EmitBodyGeometry(body.geometry, mesh_path, &out);
  out << YAML::EndMap;
}

void EmitPoint(YAML::Emitter& out, const HingePointSpec& p) {
  const bool simple =
      p.R_BP0 == Eigen::Matrix3d::Identity() &&
      (p.fe_node >= 0 || (p.modal_translation.size() == 0 && p.modal_rotation.size() == 0));
  out << (simple ? YAML::Flow : YAML::Block) << YAML::BeginMap;
  out << YAML::Key << "body" << YAML::Value << p.body;
  // With fe_node the default position is the node's, so it is always written.
  if (!p.position_B.isZero(0.0) || p.fe_node >= 0) {
    out << YAML::Key << "position" << YAML::Value;
    EmitVector(out, p.position_B);
  }
  if (p.R_BP0 != Eigen::Matrix3d::Identity()) {
    out << YAML::Key << "misalignment" << YAML::Value << YAML::BeginMap << YAML::Key << "matrix"
        << YAML::Value;
    EmitMatrix(out, p.R_BP0);
    out << YAML::EndMap;
  }
  EmitModalAttachment(out, p.fe_node, p.modal_translation, p.modal_rotation);
  out << YAML::EndMap;
}

void EmitPrescribed(YAML::Emitter& out, const TimeFunctionSpec& f) {
  out << YAML::BeginMap;
  EmitTimeFunctionKeys(out, f, "constant_rate");
  out << YAML::EndMap;
}

void EmitActuator(YAML::Emitter& out, const ActuatorSpec& a, bool angle) {
  out << YAML::Key << "actuator" << YAML::Value << YAML::Flow << YAML::BeginMap;
  if (a.max != 0.0) EmitNumber(out, angle ? "max_torque" : "max_force", a.max);
  if (a.slew_rate != 0.0) {
    EmitNumber(out, "slew_rate", a.slew_rate);
    if (a.time_constant != ActuatorSpec{}.time_constant) EmitNumber(out, "time_constant", a.time_constant);
  }
  out << YAML::EndMap;
}

void EmitCoordinate(YAML::Emitter& out, const CoordinateSpec& c, bool angle) {
  // Short entries on one line: {mode: free, rate: 0.5}. Zero initial values and rates are the
  // reader's defaults and are left out.
  const bool simple = !c.spring.present && c.mode != CoordinateMode::kPrescribed;
  out << (simple ? YAML::Flow : YAML::Block) << YAML::BeginMap;
  switch (c.mode) {
    case CoordinateMode::kFree:
      out << YAML::Key << "mode" << YAML::Value << "free";
      if (c.initial != 0.0) EmitNumber(out, "initial", c.initial);
      if (c.rate != 0.0) EmitNumber(out, "rate", c.rate);
      break;
    case CoordinateMode::kLocked:
      out << YAML::Key << "mode" << YAML::Value << "locked";
      if (c.initial != 0.0) EmitNumber(out, "initial", c.initial);
      break;
    case CoordinateMode::kPrescribed:
      out << YAML::Key << "mode" << YAML::Value << "prescribed";
      out << YAML::Key << "prescribed" << YAML::Value;
      EmitPrescribed(out, c.prescribed);
      break;
    case CoordinateMode::kCommanded: {
      const CommandedSpec& cm = c.commanded;
      out << YAML::Key << "mode" << YAML::Value << "commanded";
      if (c.initial != 0.0) EmitNumber(out, "initial", c.initial);
      if (c.rate != 0.0) EmitNumber(out, "rate", c.rate);
      if (cm.kind == CommandedSpec::Kind::kAcceleration)
        out << YAML::Key << "command" << YAML::Value << "acceleration";
      if (cm.servo_time_constant != 0.0) EmitNumber(out, "servo_time_constant", cm.servo_time_constant);
      if (cm.rate_limit != 0.0) EmitNumber(out, "rate_limit", cm.rate_limit);
      if (cm.acceleration_limit != 0.0) EmitNumber(out, "acceleration_limit", cm.acceleration_limit);
      break;
    }
  }
  if (c.actuator.present) EmitActuator(out, c.actuator, angle);
  if (c.spring.present) {
    const SpringSpec& s = c.spring;
    out << YAML::Key << "spring" << YAML::Value << YAML::BeginMap;
    if (s.table_x.empty()) {
      EmitNumber(out, "stiffness", s.stiffness);
      EmitNumber(out, "neutral", s.neutral);
    } else {
      out << YAML::Key << "table" << YAML::Value;
      EmitTable(out, s.table_x, s.table_force);
    }
    if (s.damping_table_rate.empty()) {
      EmitNumber(out, "damping", s.damping);
    } else {
      out << YAML::Key << "damping_table" << YAML::Value;
      EmitTable(out, s.damping_table_rate, s.damping_table_force);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

bool IsDefaultCoordinate(const CoordinateSpec& c) {
  return c.mode == CoordinateMode::kLocked && c.initial == 0.0 && !c.spring.present &&
         !c.actuator.present;
}

void EmitHinge(YAML::Emitter& out, const HingeSpec& h) {
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << h.name;
  out << YAML::Key << "sequence" << YAML::Value << YAML::DoubleQuoted
      << kinematics::ToString(h.sequence);
  out << YAML::Key << "p" << YAML::Value;
  EmitPoint(out, h.p);
  out << YAML::Key << "q" << YAML::Value;
  EmitPoint(out, h.q);
  bool any = false;
  for (const CoordinateSpec& c : h.coordinates) any = any || !IsDefaultCoordinate(c);
  if (any) {
    out << YAML::Key << "coordinates" << YAML::Value << YAML::BeginMap;
    for (int i = 0; i < 6; ++i) {
      if (IsDefaultCoordinate(h.coordinates[i])) continue;
      out << YAML::Key << kHingeCoordinateNames[i] << YAML::Value;
      EmitCoordinate(out, h.coordinates[i], i < 3);
    }
    out << YAML::EndMap;
  }
  if (h.initial_quaternion) {
    out << YAML::Key << "initial_attitude" << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "quaternion" << YAML::Value;
    EmitVector(out, *h.initial_quaternion);
    out << YAML::EndMap;
  }
  if (h.initial_rates_Q) {
    out << YAML::Key << "initial_rates" << YAML::Value;
    EmitVector(out, *h.initial_rates_Q);
  }
  out << YAML::EndMap;
}

// target_path: the file the text is written to, for relative mesh paths (empty: as stored).
std::string FormatModel(const ModelSpec& spec, SideFiles* side, const std::string& target_path) {
  std::function<std::string(const std::string&)> mesh_path;
  if (!target_path.empty()) {
    mesh_path = [&](const std::string& file) {
      return RebaseRelativePath(file, spec.source_file, target_path);
    };
  }
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::Comment("FlexDyn model file, format version 1 (docs/model-format.md). SI units.");
  out << YAML::BeginMap;
  out << YAML::Key << "flexdyn_model" << YAML::Value << kModelFormatVersion;
  out << YAML::Key << "name" << YAML::Value << spec.name;
  const SimulationSpec& sim = spec.simulation;
  out << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap;
  EmitNumber(out, "t_end", sim.t_end);
  EmitNumber(out, "output_step", sim.output_step);
  EmitNumber(out, "rtol", sim.rtol);
  EmitNumber(out, "atol", sim.atol);
  EmitNumber(out, "max_step", sim.max_step);
  out << YAML::Key << "method" << YAML::Value
      << (sim.method == IntegrationMethod::kBdf ? "bdf" : "adams");
  out << YAML::EndMap;
  out << YAML::Key << "bodies" << YAML::Value << YAML::BeginSeq;
  for (const BodySpec& body : spec.bodies) EmitBody(out, body, side, mesh_path);
  out << YAML::EndSeq;
  out << YAML::Key << "hinges" << YAML::Value << YAML::BeginSeq;
  for (const HingeSpec& hinge : spec.hinges) EmitHinge(out, hinge);
  out << YAML::EndSeq;
  EmitEnvironmentSections(spec, &out);  // sensors, loads, environment, wheels
  EmitForceElementSection(spec, &out);  // model_file_forces.cc
  EmitControllerSection(spec.controllers, &out);
  EmitLayoutSection(spec.layout, &out);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}


// Files are written through io::WriteFileAtomically (core/io/atomic_file.h): temporary file in
// the same directory, fsync, rename; the permissions of an existing file are kept.

}  // namespace

ModelSpec ReadModelText(const std::string& text, const std::string& path,
                        Diagnostics* diagnostics) {
  ModelReader reader(path, diagnostics);
  try {
    return reader.Read(text);
  } catch (const std::exception& e) {
    // Last line of defence: a reader bug must not take the program down with it.
    diagnostics->Error(SourceLoc{path, 0, 0}, "",
                       std::string("internal error while reading the model: ") + e.what(),
                       "please report this with the model file");
    ModelSpec spec;
    spec.source_file = path;
    return spec;
  }
}

ModelSpec ReadModelFile(const std::string& path, Diagnostics* diagnostics) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) {
    diagnostics->Error(SourceLoc{path, 0, 0}, "", "'" + path + "' is a directory, not a model file");
    ModelSpec spec;
    spec.source_file = path;
    return spec;
  }
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    diagnostics->Error(SourceLoc{path, 0, 0}, "", "'" + path + "' is not a regular file");
    ModelSpec spec;
    spec.source_file = path;
    return spec;
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    diagnostics->Error(SourceLoc{path, 0, 0}, "",
                       "cannot open model file: " + std::string(std::strerror(errno)),
                       "check the path");
    ModelSpec spec;
    spec.source_file = path;
    return spec;
  }
  std::ostringstream content;
  content << file.rdbuf();
  return ReadModelText(content.str(), path, diagnostics);
}

std::string FormatModelText(const ModelSpec& spec) { return FormatModel(spec, nullptr, ""); }

bool WriteModelFile(const ModelSpec& spec, const std::string& path, std::string* error,
                    int side_file_entries) {
  SideFiles side;
  side.stem = std::filesystem::path(path).stem().string();
  side.limit = side_file_entries;
  const std::string text = FormatModel(spec, side_file_entries >= 0 ? &side : nullptr, path);
  // Side files first, so the model file never refers to a side file that is not there yet.
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  for (const auto& [name, content] : side.files) {
    if (!WriteFileAtomically((dir / name).string(), content, error)) return false;
  }
  return WriteFileAtomically(path, text, error);
}

// ---- The editor's parsers (core/io/spec_field_parse.h): the Reader above on one value ----

namespace {

bool FirstErrorOf(const Diagnostics& d, std::string* error, std::string* hint) {
  for (const Diagnostic& x : d.items())
    if (x.severity == Severity::kError) {
      *error = x.message;
      *hint = x.hint;
      return false;
    }
  return true;
}

}  // namespace

bool ParseVectorText(const std::string& text, const Dimension& dimension, int size,
                     Eigen::VectorXd* value, std::string* error, std::string* hint) {
  hint->clear();
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    *error = "YAML syntax error: " + e.msg;
    return false;
  }
  Diagnostics d;
  Reader r("", &d);
  const Item item{node, SourceLoc{}, ""};
  Eigen::VectorXd v;
  if (size >= 0) r.VectorOfSize(item, dimension, size, &v);
  else r.Vector(item, dimension, &v);
  if (!FirstErrorOf(d, error, hint)) return false;
  *value = v;
  return true;
}

std::string FormatVectorText(const Eigen::VectorXd& value) {
  YAML::Emitter out;
  EmitVector(out, value);
  return out.c_str();
}

bool ReadSideFileMatrix(const std::string& path, const std::string& model_path, Eigen::Index rows,
                        Eigen::Index cols, const std::string& why, Eigen::MatrixXd* value,
                        std::string* error, std::string* hint) {
  hint->clear();
  Diagnostics d;
  Reader r(model_path, &d);
  YAML::Node node(YAML::NodeType::Map);
  node["file"] = path;
  const Item item{node, SourceLoc{model_path, 0, 0}, ""};
  Eigen::MatrixXd m;
  std::string origin;
  if (r.SideFile(item, &m, &origin)) {
    origin = " (from side file" + origin + ")";
    r.CheckShape(item, m, rows < 0 ? m.rows() : rows, cols < 0 ? m.cols() : cols, origin, why);
  }
  if (!FirstErrorOf(d, error, hint)) return false;
  *value = m;
  return true;
}

}  // namespace flexdyn::io
