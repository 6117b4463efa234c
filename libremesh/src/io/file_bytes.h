// Whole-file reading and atomic (temporary file + rename) writing for the mesh readers and writers.
#pragma once

#include <string>
#include <string_view>

namespace remesh::io::detail {

/// The bytes of a file; throws IoError if it cannot be opened or read, or is empty.
std::string read_file_bytes(const std::string& path);

/// Writes bytes to a temporary file beside path and renames it over path; throws IoError on failure,
/// never leaving a partial file behind.
void write_file_atomically(const std::string& path, std::string_view bytes);

} // namespace remesh::io::detail
