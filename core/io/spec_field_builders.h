#pragma once
// Builders of FieldDescriptor entries for the field tables (spec_field_tables*.cc). Internal to io.
#include <string>
#include <vector>

#include "core/io/spec_fields.h"
#include "core/kinematics/rotation.h"

namespace flexdyn::io::fields {

// Accessors are written once as a reference into the spec; the const getter reuses it (it
// only reads through the reference).
template <typename T>
using RefFn = T& (*)(ModelSpec&, int);

template <typename T>
inline FieldValue Read(RefFn<T> ref, const ModelSpec& spec, int i) {
  return ref(const_cast<ModelSpec&>(spec), i);
}

inline FieldDescriptor Quantity(std::string key, std::string label, Dimension dimension, RefFn<double> ref,
                         std::string help) {
  FieldDescriptor f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = dimension == kDimensionless ? FieldKind::kNumber : FieldKind::kQuantity;
  f.dimension = dimension;
  f.help = std::move(help);
  f.get = [ref](const ModelSpec& s, int i) { return Read(ref, s, i); };
  f.set = [ref](ModelSpec* s, int i, const FieldValue& v) { ref(*s, i) = std::get<double>(v); };
  return f;
}

inline FieldDescriptor Min(FieldDescriptor f, double min, bool exclusive) {
  f.min = min;
  f.min_exclusive = exclusive;
  return f;
}

inline FieldDescriptor Range(FieldDescriptor f, double min, double max) {
  f.min = min;
  f.max = max;
  return f;
}

inline FieldDescriptor Group(FieldDescriptor f, std::string group) {
  f.group = std::move(group);
  return f;
}

inline FieldDescriptor Flag(std::string key, std::string label, RefFn<bool> ref, std::string help) {
  FieldDescriptor f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = FieldKind::kBool;
  f.help = std::move(help);
  f.get = [ref](const ModelSpec& s, int i) { return Read(ref, s, i); };
  f.set = [ref](ModelSpec* s, int i, const FieldValue& v) { ref(*s, i) = std::get<bool>(v); };
  return f;
}

inline FieldDescriptor Text(std::string key, std::string label, RefFn<std::string> ref, std::string help) {
  FieldDescriptor f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = FieldKind::kText;
  f.help = std::move(help);
  f.get = [ref](const ModelSpec& s, int i) { return Read(ref, s, i); };
  f.set = [ref](ModelSpec* s, int i, const FieldValue& v) { ref(*s, i) = std::get<std::string>(v); };
  return f;
}

/// A reference to the items of another section, by name.
inline FieldDescriptor NameRef(std::string key, std::string label, SpecSection of, bool inertial,
                        RefFn<std::string> ref, std::string help) {
  FieldDescriptor f = Text(std::move(key), std::move(label), ref, std::move(help));
  f.kind = FieldKind::kChoice;
  f.choices_from = of;
  f.choices_include_inertial = inertial;
  return f;
}

inline FieldDescriptor Vector(std::string key, std::string label, Dimension dimension,
                       RefFn<Eigen::Vector3d> ref, std::string help) {
  FieldDescriptor f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = FieldKind::kVector3;
  f.dimension = dimension;
  f.help = std::move(help);
  f.get = [ref](const ModelSpec& s, int i) { return Read(ref, s, i); };
  f.set = [ref](ModelSpec* s, int i, const FieldValue& v) {
    ref(*s, i) = std::get<Eigen::Vector3d>(v);
  };
  return f;
}

/// A choice stored as an enum or int: get/set convert through the choice's position.
template <typename Get, typename Set>
inline FieldDescriptor Choice(std::string key, std::string label, std::vector<std::string> choices,
                       Get get, Set set, std::string help) {
  FieldDescriptor f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = FieldKind::kChoice;
  f.choices = choices;
  f.help = std::move(help);
  f.get = [get, choices](const ModelSpec& s, int i) {
    const int k = get(s, i);
    return FieldValue(k >= 0 && k < static_cast<int>(choices.size()) ? choices[k] : "");
  };
  f.set = [set, choices](ModelSpec* s, int i, const FieldValue& v) {
    const std::string& text = std::get<std::string>(v);
    for (size_t k = 0; k < choices.size(); ++k)
      if (choices[k] == text) set(s, i, static_cast<int>(k));
  };
  return f;
}

inline std::vector<std::string> SequenceNames() {
  std::vector<std::string> names;
  for (int k = 1; k <= 12; ++k) names.push_back(kinematics::ToString(kinematics::EulerSequence(k)));
  return names;
}

/// Misalignment R_BP0 edited as the angles of sequence 123 (the file's default form).
inline FieldDescriptor Misalignment(std::string key, RefFn<Eigen::Matrix3d> ref) {
  FieldDescriptor f;
  f.key = std::move(key);
  f.label = "Misalignment (123)";
  f.kind = FieldKind::kVector3;
  f.dimension = kAngle;
  f.help = "orientation R_BP0 of the triad in B, as angles of the sequence 123";
  f.get = [ref](const ModelSpec& s, int i) {
    const Eigen::Matrix3d& R = ref(const_cast<ModelSpec&>(s), i);
    return FieldValue(kinematics::CalcEulerAngles(kinematics::EulerSequence::k123, R));
  };
  f.set = [ref](ModelSpec* s, int i, const FieldValue& v) {
    ref(*s, i) = kinematics::CalcRotationMatrix<double>(kinematics::EulerSequence::k123,
                                                        std::get<Eigen::Vector3d>(v));
  };
  return f;
}

}  // namespace flexdyn::io::fields
