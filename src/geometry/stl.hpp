#pragma once
// STL files, the usual exchange format of CAD wall meshes. Reading detects binary or ASCII from
// the content (a binary file's size is 84 + 50 n bytes; an ASCII file begins with "solid"), never
// from the extension, and welds the triangle soup into an indexed mesh. STL has no unit: clod
// writes metres, and a scenario may scale what it reads.
#include <string>
#include <string_view>

#include "geometry/trimesh.hpp"

namespace clod {

enum class StlFormat { binary, ascii };

/// Reads an STL file. Vertices with bit-identical coordinates are merged (tolerance 0) or those
/// closer than `weld_tolerance` (in the file's unit). Throws clod::InputError naming the file
/// (and the line for ASCII) for an empty, truncated or malformed file, a non-finite coordinate or
/// a file without triangles.
TriMesh read_stl(const std::string& path, double weld_tolerance = 0.0);

/// The same on bytes already in memory; `source` names them in error messages.
TriMesh parse_stl(std::string_view bytes, const std::string& source, double weld_tolerance = 0.0);

/// The file content: binary (80-byte header, count, 50 bytes per triangle, 32-bit floats) or
/// ASCII (17 significant digits, so doubles survive the round trip). Normals are recomputed.
std::string stl_bytes(const TriMesh& mesh, StlFormat format = StlFormat::binary,
                      const std::string& solid_name = "clod");

/// Writes `stl_bytes` to `path`; throws std::runtime_error if the file cannot be written.
void write_stl(const TriMesh& mesh, const std::string& path, StlFormat format = StlFormat::binary,
               const std::string& solid_name = "clod");

}  // namespace clod
