#include "io/pvd_collection.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "core/text_tokens.hpp"
#include "io/xml_scan.hpp"

namespace foldkit {

std::string pvd_text(std::vector<CollectionEntry> entries) {
  for (const auto& e : entries)
    if (!std::isfinite(e.time)) throw Error("time of '" + e.file + "' is not finite");
  std::stable_sort(
      entries.begin(), entries.end(),
      [](const CollectionEntry& a, const CollectionEntry& b) { return a.time < b.time; });
  for (std::size_t i = 1; i < entries.size(); ++i)
    if (entries[i].time == entries[i - 1].time)
      throw Error("'" + entries[i - 1].file + "' and '" + entries[i].file +
                  "' have the same time " + format_number(entries[i].time) +
                  " (a collection holds one data set per time step)");
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\"\n"
      "  foldkit_version=\"" +
      xml_escape(foldkit_version()) + "\" foldkit_command_line=\"" + xml_escape(command_line()) +
      "\">\n"
      "  <Collection>\n";
  for (const auto& e : entries)
    out += "    <DataSet timestep=\"" + format_number(e.time) + "\" group=\"\" part=\"0\" file=\"" +
           xml_escape(e.file) + "\"/>\n";
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

std::string path_from_collection(const std::string& collection, const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(fs::path(collection)).lexically_normal().parent_path();
  const fs::path target = fs::absolute(fs::path(file)).lexically_normal();
  fs::path rel = target.lexically_relative(dir);
  if (rel.empty()) rel = target;
  return rel.generic_string();
}

void write_pvd(const std::string& path, const std::vector<CollectionEntry>& entries) {
  write_file_atomic(path, pvd_text(entries));
}

}  // namespace foldkit
