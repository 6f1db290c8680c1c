#pragma once
// ParaView output: particle snapshots and the box as VTK XML UnstructuredGrid (.vtu) files,
// and a VTK Collection (.pvd) that lists the snapshots against time or strain.
//
// Format (VTK XML file formats, "binary" inline encoding): <VTKFile type="UnstructuredGrid"
// version="1.0" byte_order="<host>" header_type="UInt64">; each DataArray holds the base64 of
// [UInt64 byte count][the values in host byte order], encoded as one stream. The file stays
// well-formed XML (no raw appended bytes), and is about 4/3 of the raw binary size.
//
// Every file is written atomically (path + ".tmp", then renamed); errors throw granlab::Error
// naming the path.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace granlab::io {

// One snapshot of the particles. position_m is required and sets the count N; every other
// span is either empty (the field is left out of the file) or of length N.
struct ParticleSnapshot {
  std::span<const Vec3> position_m;       // centres [m] -> the points
  std::span<const Vec3> velocity_m_s;     // -> PointData "velocity" [m/s], Float64 x3
  std::span<const Vec3> displacement_m;   // -> "displacement" [m], Float64 x3
  std::span<const double> radius_m;       // -> "radius" [m], Float64
  std::span<const int> layer;             // -> "layer", Int32 (colouring layer index)
  std::span<const int> contacts;          // -> "contacts", Int32 (number of contacts)
  std::span<const int> sliding_contacts;  // -> "sliding_contacts", Int32
  std::span<const std::uint64_t> id;      // -> "id", UInt64 (particle identifier)
};

// Points = centres, one VTK_VERTEX cell per particle (so ParaView's Glyph filter can draw
// spheres scaled by "radius").
void write_vtu(const std::string& path, const ParticleSnapshot& snapshot);

// The box [lo, hi] (metres; lo < hi in every component) as its 8 corners and 12 VTK_LINE
// edges, so that it shows as a wireframe around the particles.
void write_box_vtu(const std::string& path, Vec3 lo_m, Vec3 hi_m);

// A VTK Collection file: <DataSet timestep=".." part=".." file=".."/> per entry, in the order
// added. `file_relative` is the data file's path relative to the .pvd's folder; `part` puts
// several files at one time step into one multiblock (e.g. 0 = particles, 1 = box).
class PvdCollection {
 public:
  void add(double time_or_strain, const std::string& file_relative, int part = 0);
  void write(const std::string& path) const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double time;
    std::string file;
    int part;
  };
  std::vector<Entry> entries_;
};

// Standard base64 (RFC 4648, with '=' padding) of `bytes`; used for the DataArrays.
std::string base64_encode(std::span<const unsigned char> bytes);

}  // namespace granlab::io
