// ParaView data collections (.pvd): one XML file listing VTK XML files with a
// time value each, so ParaView plays a series of surfaces (or states) as an
// animation over gestational age (docs/design.md section 3.3).
//
//   <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//     <Collection>
//       <DataSet timestep="22" group="" part="0" file="surface-GA22.vtu"/>
//       ...
//
// ParaView resolves file= relative to the folder of the .pvd.
#pragma once
#include <string>
#include <vector>

namespace foldkit {

struct CollectionEntry {
  double time;       // the time step (GA in weeks for foldkit series)
  std::string file;  // as it will appear in file=, relative to the .pvd's folder
};

// The .pvd text, entries in increasing time. Throws Error when two entries
// share a time (ParaView would show only one of them) or a time is not finite.
std::string pvd_text(std::vector<CollectionEntry> entries);

// `file` as seen from the folder holding `collection` (both relative to the
// working directory or absolute; no symbolic links resolved), with '/'.
std::string path_from_collection(const std::string& collection, const std::string& file);

// Writes pvd_text(entries) to `path` atomically.
void write_pvd(const std::string& path, const std::vector<CollectionEntry>& entries);

}  // namespace foldkit
