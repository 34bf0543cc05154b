// src/analysis/fields.hpp: the analysis output's fields, listed once. Each field has a
// name, a unit (in the code's units: d, m, k = 1), the frame it is measured in (where one
// applies), a description and how to read it from an analysis. The analysis file's HDF5
// attributes (/summary, /pdf, /spectrum, /autocorrelation, /segments), the JSON object of
// `granudrag analyze --json` (the summary's fields at the top level, the others under
// "pdf", "spectrum", "autocorrelation", "segments") and `granudrag analyze --fields` are
// all written from these lists, so the formats cannot drift apart.
#pragma once
#include <hdf5.h>

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace gd {

struct RunAnalysis;

// Booleans are JSON booleans and HDF5 int64 0/1.
using FieldValue = std::variant<bool, std::int64_t, double, std::string>;

// The FieldValue alternative a field's getter returns (fields.cpp derives it from the getter).
enum class FieldType { Bool, Int, Number, Text };

struct Field {
  std::string_view name;
  FieldType type;
  std::string_view unit, frame, description;
  FieldValue (*get)(const RunAnalysis&);
};
const char* type_name(FieldType t);

// One group of fields: its HDF5 group and JSON key ("" for the summary: the top level),
// and whether the analysis holds it (pdf, spectrum, segments are computed on request).
struct FieldGroup {
  std::string_view name;
  std::span<const Field> fields;
  bool (*present)(const RunAnalysis&);
};

// Every group, the summary first.
std::span<const FieldGroup> analysis_fields();

// The group's fields as attributes of the HDF5 object `loc`.
void write_field_attrs(hid_t loc, const FieldGroup& g, const RunAnalysis& a);
// The group's fields as members of `j`, in order (non-finite numbers become null when
// printed).
void put_fields(nlohmann::ordered_json& j, const FieldGroup& g, const RunAnalysis& a);
// The lists themselves: a text table or a JSON array of {group, name, type, unit, frame,
// description} (`granudrag analyze --fields [--json]`).
std::string fields_text();
std::string fields_json_text();

}  // namespace gd
