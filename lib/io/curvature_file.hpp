// FreeSurfer per-vertex "curv" files (lh.curv, lh.sulc, lh.thickness, ...),
// the new format FreeSurfer has written since version 2: the 3 bytes FF FF FF,
// int32 #V, int32 #F, int32 values per vertex (1), then #V float32 values,
// all big-endian. Little-endian files (magic read as FF FF FF too, so told
// apart by the counts: values per vertex 1 and a size that matches) are
// accepted. The old format (3-byte counts, int16 values / 100) is refused.
#pragma once
#include <string>
#include <vector>

namespace foldkit {

// One value per vertex, as stored (units of the measure: 1/mm for curv, mm
// for sulc and thickness). `source` names the data in messages. Throws
// Error when the bytes are not a new-format curv file or are truncated.
std::vector<double> parse_curvature(const std::string& bytes, const std::string& source);

// Reads the file at `path` ("-" = stdin); errors name the path.
std::vector<double> read_curvature(const std::string& path);

// The array name FreeSurfer's file name implies: the part after "lh." or
// "rh." ("lh.sulc" -> "sulc"), else the file name itself without folders.
std::string curvature_name(const std::string& path);

}  // namespace foldkit
