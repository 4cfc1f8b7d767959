#pragma once
// Reads a case file (TOML, SI units; every key in docs/case-file.md) into a validated CaseSpec.
// Whatever is wrong with the file -- I/O, syntax, an unknown or misspelt key, a missing, mistyped
// or impossible value, an unknown name -- is refused with a CaseError that locates it.

#include <filesystem>
#include <string_view>

#include "shard/case/case_error.hpp"
#include "shard/case/case_spec.hpp"

namespace shard {

/// Reads and validates the case file at path; throws CaseError (naming path) if it cannot.
CaseSpec read_case_file(const std::filesystem::path& path);

/// Reads and validates a case given as TOML text. name_for_messages is the file name that errors,
/// CaseSpec::file and every SourcePosition carry; throws CaseError.
CaseSpec read_case_string(std::string_view toml_text,
                          const std::filesystem::path& name_for_messages);

}  // namespace shard
