// The force-deflection functions of the case (README "Case format", "functions"): CVS constant,
// table and polynomial functions of one or two parts, named in "functions" or written inline
// where they are used, read in the dimensions of the place that uses them.
#pragma once

#include "core/force_function.hpp"
#include "pipeline/case/case_files.hpp"
#include "pipeline/json/json_reader.hpp"
#include "pipeline/units/units.hpp"

#include <map>
#include <string>
#include <vector>

namespace cvs {

// The named functions of the case and its includes (merged by name), read at each use: a
// function's numbers take the dimensions of the place that uses it (force against length for a
// force-deflection function, a factor against length for R, G and friction), each in the units of
// the file that wrote it.
using NamedFunctions = std::map<std::string, JsonValue>;

// The named functions of the case's files, each checked against the schema (in no dimension yet).
NamedFunctions named_functions(const std::vector<NamedEntry>& entries);

// A function slot: a named function (string) or an inline function object.
ForceFunction read_function(const JsonValue& value, Dimension x, Dimension y, const NamedFunctions& functions);

// An optional slot of `object` (R or G of a contact or a belt): reads it into `function` and
// returns true when the key is there; false (and `function` untouched) otherwise.
bool read_optional_function(const JsonObject& object, const std::string& key, Dimension x, Dimension y,
                            const NamedFunctions& functions, ForceFunction& function);

} // namespace cvs
