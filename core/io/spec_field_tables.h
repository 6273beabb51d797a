#pragma once
// The per-section field tables behind io::SectionFields (core/io/spec_fields.h). Internal to io.
#include <vector>

#include "core/io/spec_fields.h"

namespace flexdyn::io {

std::vector<FieldDescriptor> MakeModelFields();
std::vector<FieldDescriptor> MakeSimulationFields();
std::vector<FieldDescriptor> MakeEnvironmentFields();
std::vector<FieldDescriptor> MakeBodyFields();
std::vector<FieldDescriptor> MakeHingeFields();
std::vector<FieldDescriptor> MakeSensorFields();
std::vector<FieldDescriptor> MakeWheelFields();
/// core/io/spec_field_tables_body.cc: shapes of bodies[b].geometry, and the flexible-body
/// fields MakeBodyFields appends.
std::vector<FieldDescriptor> MakeGeometryFields();
void AppendFlexibleBodyFields(std::vector<FieldDescriptor>* fields);
/// core/io/spec_field_tables_environment.cc: surfaces, the sensors' relative and FE fields, solar
/// pressure and atmosphere.
std::vector<FieldDescriptor> MakeSurfaceFields();
void AppendSensorPointFields(std::vector<FieldDescriptor>* fields);
void AppendEnvironmentForceFields(std::vector<FieldDescriptor>* fields);
std::vector<FieldDescriptor> MakeLoadFields();
/// core/io/spec_field_tables_control.cc: controllers (name, outputs, roles), their blocks
/// (kControllerBlock) and the thermal models.
std::vector<FieldDescriptor> MakeControllerFields();
std::vector<FieldDescriptor> MakeControllerBlockFields();
std::vector<FieldDescriptor> MakeThermalFields();
/// core/io/spec_field_tables_forces.cc: force_elements (springs, tethers, bushings).
std::vector<FieldDescriptor> MakeForceElementFields();

}  // namespace flexdyn::io
