#include "io/vtu_writer.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "core/atomic_file.hpp"

namespace granlab::io {

namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big,
              "mixed-endian hosts are not supported");
constexpr const char* byte_order =
    std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

constexpr std::uint8_t vtk_vertex = 1;
constexpr std::uint8_t vtk_line = 3;

std::string xml_attribute(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

// <DataArray> with the inline "binary" encoding: base64 of [UInt64 byte count][values].
template <typename T>
void data_array(std::string& xml, const char* vtk_type, const char* name, int components,
                std::span<const T> values) {
  const std::uint64_t nbytes = values.size() * sizeof(T);
  std::vector<unsigned char> bytes(sizeof(nbytes) + nbytes);
  std::memcpy(bytes.data(), &nbytes, sizeof(nbytes));
  if (nbytes > 0) std::memcpy(bytes.data() + sizeof(nbytes), values.data(), nbytes);
  xml += fmt::format("        <DataArray type=\"{}\"", vtk_type);
  if (name != nullptr) xml += fmt::format(" Name=\"{}\"", name);
  xml += fmt::format(" NumberOfComponents=\"{}\" format=\"binary\">\n          ", components);
  xml += base64_encode(bytes);
  xml += "\n        </DataArray>\n";
}

std::vector<double> flatten(std::span<const Vec3> v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& p : v) {
    out.push_back(p.x);
    out.push_back(p.y);
    out.push_back(p.z);
  }
  return out;
}

// The whole file around a list of points and cells given as connectivity/offsets/types.
std::string unstructured_grid(std::span<const Vec3> points, std::span<const std::int64_t> conn,
                              std::span<const std::int64_t> offsets,
                              std::span<const std::uint8_t> types,
                              const std::string& point_data_attributes,
                              const std::string& point_data) {
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += fmt::format(
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"{}\" "
      "header_type=\"UInt64\">\n",
      byte_order);
  xml += "  <UnstructuredGrid>\n";
  xml += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", points.size(),
                     types.size());
  xml += fmt::format("      <PointData{}>\n", point_data_attributes);
  xml += point_data;
  xml += "      </PointData>\n";
  xml += "      <Points>\n";
  const std::vector<double> xyz = flatten(points);
  data_array<double>(xml, "Float64", "Points", 3, xyz);
  xml += "      </Points>\n";
  xml += "      <Cells>\n";
  data_array<std::int64_t>(xml, "Int64", "connectivity", 1, conn);
  data_array<std::int64_t>(xml, "Int64", "offsets", 1, offsets);
  data_array<std::uint8_t>(xml, "UInt8", "types", 1, types);
  xml += "      </Cells>\n";
  xml += "    </Piece>\n";
  xml += "  </UnstructuredGrid>\n";
  xml += "</VTKFile>\n";
  return xml;
}

template <typename T>
void check_length(const std::string& path, const char* field, std::span<const T> values,
                  std::size_t n) {
  if (!values.empty() && values.size() != n)
    throw Error(
        fmt::format("{}: snapshot field '{}' has {} values, expected {} (one per "
                    "particle) or none",
                    path, field, values.size(), n));
}

}  // namespace

std::string base64_encode(std::span<const unsigned char> bytes) {
  static constexpr char alphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 3 <= bytes.size(); k += 3) {
    const std::uint32_t w = (std::uint32_t{bytes[k]} << 16) | (std::uint32_t{bytes[k + 1]} << 8) |
                            std::uint32_t{bytes[k + 2]};
    out += alphabet[(w >> 18) & 63U];
    out += alphabet[(w >> 12) & 63U];
    out += alphabet[(w >> 6) & 63U];
    out += alphabet[w & 63U];
  }
  const std::size_t rest = bytes.size() - k;
  if (rest > 0) {
    std::uint32_t w = std::uint32_t{bytes[k]} << 16;
    if (rest == 2) w |= std::uint32_t{bytes[k + 1]} << 8;
    out += alphabet[(w >> 18) & 63U];
    out += alphabet[(w >> 12) & 63U];
    out += rest == 2 ? alphabet[(w >> 6) & 63U] : '=';
    out += '=';
  }
  return out;
}

void write_vtu(const std::string& path, const ParticleSnapshot& s) {
  const std::size_t n = s.position_m.size();
  check_length(path, "velocity_m_s", s.velocity_m_s, n);
  check_length(path, "displacement_m", s.displacement_m, n);
  check_length(path, "radius_m", s.radius_m, n);
  check_length(path, "layer", s.layer, n);
  check_length(path, "contacts", s.contacts, n);
  check_length(path, "sliding_contacts", s.sliding_contacts, n);
  check_length(path, "id", s.id, n);

  std::string attributes;
  if (!s.radius_m.empty()) attributes += " Scalars=\"radius\"";
  if (!s.velocity_m_s.empty()) attributes += " Vectors=\"velocity\"";

  std::string pd;
  if (!s.radius_m.empty()) data_array<double>(pd, "Float64", "radius", 1, s.radius_m);
  if (!s.velocity_m_s.empty())
    data_array<double>(pd, "Float64", "velocity", 3, flatten(s.velocity_m_s));
  if (!s.displacement_m.empty())
    data_array<double>(pd, "Float64", "displacement", 3, flatten(s.displacement_m));
  static_assert(sizeof(int) == 4, "Int32 arrays are written from int");
  if (!s.layer.empty()) data_array<int>(pd, "Int32", "layer", 1, s.layer);
  if (!s.contacts.empty()) data_array<int>(pd, "Int32", "contacts", 1, s.contacts);
  if (!s.sliding_contacts.empty())
    data_array<int>(pd, "Int32", "sliding_contacts", 1, s.sliding_contacts);
  if (!s.id.empty()) data_array<std::uint64_t>(pd, "UInt64", "id", 1, s.id);

  std::vector<std::int64_t> conn(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    conn[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  const std::vector<std::uint8_t> types(n, vtk_vertex);
  write_file_atomic(path,
                         unstructured_grid(s.position_m, conn, offsets, types, attributes, pd));
}

void write_box_vtu(const std::string& path, Vec3 lo, Vec3 hi) {
  for (int k = 0; k < 3; ++k)
    if (!(std::isfinite(lo[k]) && std::isfinite(hi[k]) && lo[k] < hi[k]))
      throw Error(
          fmt::format("{}: box corner lo = ({}, {}, {}) m must be below hi = ({}, {}, "
                      "{}) m in every component",
                      path, lo.x, lo.y, lo.z, hi.x, hi.y, hi.z));
  // Corners in VTK hexahedron order: bottom face (z = lo) counter-clockwise, then the top.
  const std::vector<Vec3> corners = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                                     {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                                     {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  const std::vector<std::int64_t> conn = {0, 1, 1, 2, 2, 3, 3, 0,   // bottom
                                          4, 5, 5, 6, 6, 7, 7, 4,   // top
                                          0, 4, 1, 5, 2, 6, 3, 7};  // verticals
  std::vector<std::int64_t> offsets(12);
  for (std::size_t e = 0; e < 12; ++e) offsets[e] = static_cast<std::int64_t>(2 * (e + 1));
  const std::vector<std::uint8_t> types(12, vtk_line);
  write_file_atomic(path, unstructured_grid(corners, conn, offsets, types, "", ""));
}

void PvdCollection::add(double time_or_strain, const std::string& file_relative, int part) {
  if (!std::isfinite(time_or_strain))
    throw Error(
        fmt::format("PVD entry '{}': time {} is not finite", file_relative, time_or_strain));
  if (file_relative.empty()) throw Error("PVD entry: empty file name");
  entries_.push_back(Entry{time_or_strain, file_relative, part});
}

void PvdCollection::write(const std::string& path) const {
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml +=
      fmt::format("<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"{}\">\n", byte_order);
  xml += "  <Collection>\n";
  for (const Entry& e : entries_)
    xml += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"{}\" file=\"{}\"/>\n",
                       e.time, e.part, xml_attribute(e.file));
  xml += "  </Collection>\n";
  xml += "</VTKFile>\n";
  write_file_atomic(path, xml);
}

}  // namespace granlab::io
