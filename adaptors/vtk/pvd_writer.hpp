// PVD collection: the small XML file ParaView opens as a time series of VTU files (one per cycle).
// VTK 9.1 has no PVD writer class, so the XML is built with VTK's vtkXMLDataElement and printed by
// vtkXMLUtilities; written through atomic_file.
//
//   <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//     <Collection>
//       <DataSet timestep="0" group="" part="0" file="cycle_000.vtu"/>
//       ...
#pragma once

#include <filesystem>
#include <vector>

namespace rebay {

struct PvdEntry {
  double timestep = 0.0;          // the cycle number, or a physical time
  std::filesystem::path file;     // a VTU (a path as usual: absolute or relative to the working
                                  // directory); written relative to the PVD's directory
  int part = 0;
};

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

// A series that rewrites its PVD (atomically) each time an entry is added, so the collection on disk
// always lists exactly the VTU files completed so far.
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path path) : path_(std::move(path)) {}
  void add(double timestep, const std::filesystem::path& file, int part = 0);
  const std::vector<PvdEntry>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<PvdEntry> entries_;
};

}  // namespace rebay
