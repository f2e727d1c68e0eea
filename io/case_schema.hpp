#pragma once
/// @file case_schema.hpp
/// @brief The case schema: every section and key of a case file, its type, unit and range, and
/// the rules that join keys (a fluid block inside the domain, a wall normal perpendicular to the
/// wall, a period of whole spacings, ...). cases/README.md documents each key.
#include "io/case_file.hpp"
#include "io/toml_table_reader.hpp"

namespace sph::io {

/// Reads and checks the whole (overridden) case into `out`, appending one line per problem.
void validateCase(const toml::table& root, CaseFile& out, Problems& problems);

}  // namespace sph::io
