// VTU/PVD writer: the XML structure, the counts, and the base64 payloads decode back to the
// values written; the files read back in python's XML parser and (if installed) VTK itself.

#include "io/vtu_writer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <set>
#include <utility>

#include "core/error.hpp"
#include "io/shell_command.hpp"

namespace granlab::io {
namespace {

using granlab::testing::read_file;
using granlab::testing::run_command;
using granlab::testing::scratch_dir;

// Independent RFC 4648 decoder (the test must not trust the encoder under test).
std::vector<unsigned char> base64_decode(const std::string& text) {
  std::vector<unsigned char> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char ch : text) {
    int v = -1;
    if (ch >= 'A' && ch <= 'Z')
      v = ch - 'A';
    else if (ch >= 'a' && ch <= 'z')
      v = ch - 'a' + 26;
    else if (ch >= '0' && ch <= '9')
      v = ch - '0' + 52;
    else if (ch == '+')
      v = 62;
    else if (ch == '/')
      v = 63;
    else if (ch == '=')
      break;
    else
      continue;  // whitespace
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xFFU));
    }
  }
  return out;
}

// The decoded payload of the DataArray Name="name" (after checking its UInt64 byte count).
std::vector<unsigned char> payload(const std::string& xml, const std::string& name) {
  const auto at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) ADD_FAILURE() << "no DataArray " << name;
  if (at == std::string::npos) return {};
  const auto open = xml.find('>', at);
  const auto close = xml.find("</DataArray>", open);
  const auto bytes = base64_decode(xml.substr(open + 1, close - open - 1));
  EXPECT_GE(bytes.size(), 8U);
  if (bytes.size() < 8) return {};
  std::uint64_t count = 0;
  std::memcpy(&count, bytes.data(), 8);
  EXPECT_EQ(count, bytes.size() - 8) << name << ": header byte count";
  return {bytes.begin() + 8, bytes.end()};
}

template <typename T>
std::vector<T> values(const std::string& xml, const std::string& name) {
  const auto bytes = payload(xml, name);
  EXPECT_EQ(bytes.size() % sizeof(T), 0U);
  std::vector<T> out(bytes.size() / sizeof(T));
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

std::string attribute_of(const std::string& xml, const std::string& element,
                         const std::string& attr) {
  const auto e = xml.find("<" + element);
  const auto a = xml.find(attr + "=\"", e);
  const auto b = a + attr.size() + 2;
  return xml.substr(b, xml.find('"', b) - b);
}

struct Particles {
  std::vector<Vec3> pos, vel, disp;
  std::vector<double> radius;
  std::vector<int> layer, contacts, sliding;
  std::vector<std::uint64_t> id;

  explicit Particles(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const double d = static_cast<double>(i);
      pos.push_back({1e-3 * d, 2e-3 * d + 0.1, -5e-4 * d});
      vel.push_back({0.1 + d, -d / 3.0, 1.0 / (d + 1.0)});
      disp.push_back({1e-6 * d, 0.0, -2e-6 * d});
      radius.push_back(5e-4 + 1e-7 * d);
      layer.push_back(static_cast<int>(i % 7));
      contacts.push_back(static_cast<int>(i % 13));
      sliding.push_back(static_cast<int>(i % 3));
      id.push_back(0xFFFF'FFFF'0000'0000ULL + i);  // needs all 64 bits
    }
  }
  ParticleSnapshot snapshot() const {
    return ParticleSnapshot{pos, vel, disp, radius, layer, contacts, sliding, id};
  }
};

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (const auto& p : v) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}

TEST(VtuWriter, EveryArrayDecodesBackToTheValuesWritten) {
  const auto dir = scratch_dir("io_vtu_values");
  const Particles p(10000);
  const auto path = (dir / "snap.vtu").string();
  write_vtu(path, p.snapshot());
  const std::string xml = read_file(path);

  ASSERT_EQ(xml.rfind("<?xml version=\"1.0\"?>", 0), 0U);
  EXPECT_EQ(attribute_of(xml, "VTKFile", "type"), "UnstructuredGrid");
  EXPECT_EQ(attribute_of(xml, "VTKFile", "header_type"), "UInt64");
  EXPECT_EQ(attribute_of(xml, "VTKFile", "byte_order"), "LittleEndian");  // x86/ARM hosts
  EXPECT_EQ(attribute_of(xml, "Piece", "NumberOfPoints"), "10000");
  EXPECT_EQ(attribute_of(xml, "Piece", "NumberOfCells"), "10000");

  EXPECT_EQ(values<double>(xml, "Points"), flat(p.pos));
  EXPECT_EQ(values<double>(xml, "velocity"), flat(p.vel));
  EXPECT_EQ(values<double>(xml, "displacement"), flat(p.disp));
  EXPECT_EQ(values<double>(xml, "radius"), p.radius);
  EXPECT_EQ(values<std::int32_t>(xml, "layer"), p.layer);
  EXPECT_EQ(values<std::int32_t>(xml, "contacts"), p.contacts);
  EXPECT_EQ(values<std::int32_t>(xml, "sliding_contacts"), p.sliding);
  EXPECT_EQ(values<std::uint64_t>(xml, "id"), p.id);

  const auto conn = values<std::int64_t>(xml, "connectivity");
  const auto offsets = values<std::int64_t>(xml, "offsets");
  const auto types = values<std::uint8_t>(xml, "types");
  ASSERT_EQ(conn.size(), 10000U);
  ASSERT_EQ(offsets.size(), 10000U);
  ASSERT_EQ(types.size(), 10000U);
  for (std::size_t i = 0; i < 10000; ++i) {
    ASSERT_EQ(conn[i], static_cast<std::int64_t>(i));
    ASSERT_EQ(offsets[i], static_cast<std::int64_t>(i + 1));
    ASSERT_EQ(types[i], 1U);  // VTK_VERTEX
  }
  // Compact: per particle 10 doubles + 3 Int32 + 1 UInt64 + 2 Int64 + 1 UInt8 = 125 bytes,
  // 4/3 of that in base64, about 167 characters.
  EXPECT_LT(xml.size(), 10000U * 170U);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(VtuWriter, EmptySpansLeaveTheirFieldsOut) {
  const auto dir = scratch_dir("io_vtu_partial");
  const Particles p(5);
  ParticleSnapshot s;
  s.position_m = p.pos;
  s.radius_m = p.radius;
  const auto path = (dir / "snap.vtu").string();
  write_vtu(path, s);
  const std::string xml = read_file(path);
  EXPECT_EQ(values<double>(xml, "radius"), p.radius);
  for (const char* absent : {"velocity", "displacement", "layer", "contacts", "id"})
    EXPECT_EQ(xml.find(std::string("Name=\"") + absent + "\""), std::string::npos) << absent;
  EXPECT_EQ(xml.find("Vectors="), std::string::npos);
}

TEST(VtuWriter, AFieldOfTheWrongLengthIsAnErrorNamingThePathAndField) {
  const auto dir = scratch_dir("io_vtu_mismatch");
  const Particles p(5);
  const std::vector<double> short_radius(4, 1e-3);
  ParticleSnapshot s = p.snapshot();
  s.radius_m = short_radius;
  const auto path = (dir / "bad.vtu").string();
  try {
    write_vtu(path, s);
    FAIL() << "expected granlab::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("radius_m"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(VtuWriter, UnwritableFolderIsAnErrorNamingThePath) {
  const auto dir = scratch_dir("io_vtu_nofolder");
  const auto path = (dir / "missing" / "snap.vtu").string();
  const Particles p(3);
  try {
    write_vtu(path, p.snapshot());
    FAIL() << "expected granlab::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(VtuWriter, RewritingReplacesTheFileAndLeavesNoTmp) {
  const auto dir = scratch_dir("io_vtu_rewrite");
  const auto path = (dir / "snap.vtu").string();
  write_vtu(path, Particles(50).snapshot());
  write_vtu(path, Particles(7).snapshot());
  EXPECT_EQ(attribute_of(read_file(path), "Piece", "NumberOfPoints"), "7");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& f : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1U);
}

TEST(BoxVtu, TwelveDistinctEdgesAlongTheAxes) {
  const auto dir = scratch_dir("io_vtu_box");
  const auto path = (dir / "box.vtu").string();
  const Vec3 lo{-0.01, 0.0, 0.002}, hi{0.02, 0.03, 0.05};
  write_box_vtu(path, lo, hi);
  const std::string xml = read_file(path);
  EXPECT_EQ(attribute_of(xml, "Piece", "NumberOfPoints"), "8");
  EXPECT_EQ(attribute_of(xml, "Piece", "NumberOfCells"), "12");
  const auto pts = values<double>(xml, "Points");
  ASSERT_EQ(pts.size(), 24U);
  std::set<std::array<double, 3>> corners;
  for (std::size_t c = 0; c < 8; ++c) {
    for (int k = 0; k < 3; ++k) {
      const double v = pts[3 * c + static_cast<std::size_t>(k)];
      EXPECT_TRUE(v == lo[k] || v == hi[k]);
    }
    corners.insert({pts[3 * c], pts[3 * c + 1], pts[3 * c + 2]});
  }
  EXPECT_EQ(corners.size(), 8U);
  const auto conn = values<std::int64_t>(xml, "connectivity");
  const auto offsets = values<std::int64_t>(xml, "offsets");
  const auto types = values<std::uint8_t>(xml, "types");
  ASSERT_EQ(conn.size(), 24U);
  ASSERT_EQ(offsets.size(), 12U);
  ASSERT_EQ(types.size(), 12U);
  std::set<std::pair<std::int64_t, std::int64_t>> edges;
  for (std::size_t e = 0; e < 12; ++e) {
    EXPECT_EQ(types[e], 3U);  // VTK_LINE
    EXPECT_EQ(offsets[e], static_cast<std::int64_t>(2 * e + 2));
    const auto a = static_cast<std::size_t>(conn[2 * e]);
    const auto b = static_cast<std::size_t>(conn[2 * e + 1]);
    ASSERT_LT(a, 8U);
    ASSERT_LT(b, 8U);
    int differing = 0;
    for (std::size_t k = 0; k < 3; ++k) differing += pts[3 * a + k] != pts[3 * b + k] ? 1 : 0;
    EXPECT_EQ(differing, 1) << "edge " << a << "-" << b << " is not along an axis";
    edges.insert(std::minmax(conn[2 * e], conn[2 * e + 1]));
  }
  EXPECT_EQ(edges.size(), 12U);
}

TEST(BoxVtu, InvertedBoxIsAnError) {
  const auto dir = scratch_dir("io_vtu_box_bad");
  const auto path = (dir / "box.vtu").string();
  EXPECT_THROW(write_box_vtu(path, {0, 0, 0}, {1, 0, 1}), Error);
  EXPECT_THROW(write_box_vtu(path, {0, 0, 2}, {1, 1, 1}), Error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Base64, KnownVectorsOfRfc4648) {
  const auto enc = [](const std::string& s) {
    return base64_encode(
        std::span<const unsigned char>(reinterpret_cast<const unsigned char*>(s.data()), s.size()));
  };
  EXPECT_EQ(enc(""), "");
  EXPECT_EQ(enc("f"), "Zg==");
  EXPECT_EQ(enc("fo"), "Zm8=");
  EXPECT_EQ(enc("foo"), "Zm9v");
  EXPECT_EQ(enc("foob"), "Zm9vYg==");
  EXPECT_EQ(enc("fooba"), "Zm9vYmE=");
  EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
  const std::vector<unsigned char> high = {0xFF, 0xFE, 0x00, 0x80};
  EXPECT_EQ(base64_encode(high), "//4AgA==");
}

TEST(PvdCollection, ListsTheFilesInOrderWithTheirTimes) {
  const auto dir = scratch_dir("io_pvd");
  PvdCollection pvd;
  pvd.add(0.0, "snapshots/s_000000.vtu");
  pvd.add(0.0, "snapshots/box_000000.vtu", 1);
  pvd.add(0.0125, "snapshots/s_000100.vtu");
  pvd.add(0.1, "snapshots/a&b.vtu");
  EXPECT_THROW(pvd.add(std::nan(""), "x.vtu"), Error);
  EXPECT_EQ(pvd.size(), 4U);
  const auto path = (dir / "snapshots.pvd").string();
  pvd.write(path);
  const std::string xml = read_file(path);
  EXPECT_EQ(attribute_of(xml, "VTKFile", "type"), "Collection");
  const auto a = xml.find(R"(timestep="0" group="" part="0" file="snapshots/s_000000.vtu")");
  const auto b = xml.find(R"(timestep="0" group="" part="1" file="snapshots/box_000000.vtu")");
  const auto c = xml.find(R"(timestep="0.0125" group="" part="0" file="snapshots/s_000100.vtu")");
  const auto d = xml.find(R"(file="snapshots/a&amp;b.vtu")");
  ASSERT_NE(a, std::string::npos) << xml;
  ASSERT_NE(b, std::string::npos) << xml;
  ASSERT_NE(c, std::string::npos) << xml;
  ASSERT_NE(d, std::string::npos) << xml;
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
  EXPECT_LT(c, d);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

// Python's XML parser: well-formed, the element tree VTK expects, counts consistent with the
// decoded payload sizes.
TEST(VtuWriter, WellFormedXmlWithConsistentCountsInPython) {
  if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const auto dir = scratch_dir("io_vtu_python_xml");
  write_vtu((dir / "snap.vtu").string(), Particles(321).snapshot());
  write_box_vtu((dir / "box.vtu").string(), {0, 0, 0}, {1, 2, 3});
  PvdCollection pvd;
  pvd.add(0.0, "snap.vtu");
  pvd.add(0.0, "box.vtu", 1);
  pvd.write((dir / "all.pvd").string());
  granlab::testing::write_file(dir / "check.py", R"PY(
import base64, struct, sys
import xml.etree.ElementTree as ET
sizes = {"Float64": 8, "Int64": 8, "UInt64": 8, "Int32": 4, "UInt8": 1}
def check(path, npts, ncells):
    root = ET.parse(path).getroot()
    assert root.tag == "VTKFile" and root.get("type") == "UnstructuredGrid", root.attrib
    assert root.get("header_type") == "UInt64"
    piece = root.find("UnstructuredGrid/Piece")
    assert int(piece.get("NumberOfPoints")) == npts and int(piece.get("NumberOfCells")) == ncells
    def arr(da):
        raw = base64.b64decode("".join(da.text.split()))
        (n,) = struct.unpack("<Q", raw[:8])
        assert n == len(raw) - 8, (da.get("Name"), n, len(raw))
        return len(raw[8:]) // sizes[da.get("type")] // int(da.get("NumberOfComponents"))
    assert arr(piece.find("Points/DataArray")) == npts
    for da in piece.findall("PointData/DataArray"):
        assert arr(da) == npts, da.get("Name")
    cells = {da.get("Name"): da for da in piece.findall("Cells/DataArray")}
    assert arr(cells["offsets"]) == ncells and arr(cells["types"]) == ncells
    return [da.get("Name") for da in piece.findall("PointData/DataArray")]
names = check(sys.argv[1] + "/snap.vtu", 321, 321)
assert names == ["radius", "velocity", "displacement", "layer", "contacts",
                 "sliding_contacts", "id"], names
check(sys.argv[1] + "/box.vtu", 8, 12)
col = ET.parse(sys.argv[1] + "/all.pvd").getroot()
assert col.get("type") == "Collection"
assert [d.get("file") for d in col.findall("Collection/DataSet")] == ["snap.vtu", "box.vtu"]
print("ok")
)PY");
  const auto r =
      run_command("/usr/bin/python3 " + (dir / "check.py").string() + " " + dir.string(), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n") << r.err;
}

// VTK's own reader (Debian's python3-vtk9), if installed: the files load with the values
// written. Skipped where it is not installed.
TEST(VtuWriter, ReadsBackInVtk) {
  if (!granlab::testing::python_has("vtk")) GTEST_SKIP() << "/usr/bin/python3 has no vtk module";
  const auto dir = scratch_dir("io_vtu_vtk");
  write_vtu((dir / "snap.vtu").string(), Particles(1000).snapshot());
  write_box_vtu((dir / "box.vtu").string(), {0, 0, 0}, {1, 2, 3});
  PvdCollection pvd;
  pvd.add(0.0, "snap.vtu");
  pvd.add(0.0, "box.vtu", 1);
  pvd.add(0.5, "snap.vtu");
  pvd.write((dir / "all.pvd").string());
  granlab::testing::write_file(dir / "check.py", R"PY(
import os, sys
import xml.etree.ElementTree as ET
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy as np_of
d = sys.argv[1]
def read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    assert r.GetErrorCode() == 0, path
    return r.GetOutput()
g = read(d + "/snap.vtu")
assert g.GetNumberOfPoints() == 1000 and g.GetNumberOfCells() == 1000
assert all(g.GetCellType(i) == vtk.VTK_VERTEX for i in range(1000))
i = np.arange(1000.0)
pts = np_of(g.GetPoints().GetData())
assert np.array_equal(pts, np.stack([1e-3 * i, 2e-3 * i + 0.1, -5e-4 * i], axis=1))
pd = g.GetPointData()
assert np.array_equal(np_of(pd.GetArray("radius")), 5e-4 + 1e-7 * i)
assert np.array_equal(np_of(pd.GetArray("velocity"))[:, 1], -i / 3.0)
assert np.array_equal(np_of(pd.GetArray("layer")), np.arange(1000) % 7)
assert np.array_equal(np_of(pd.GetArray("sliding_contacts")), np.arange(1000) % 3)
ids = np_of(pd.GetArray("id"))
assert ids.dtype == np.uint64 and int(ids[999]) == 0xFFFFFFFF00000000 + 999
assert pd.GetScalars().GetName() == "radius" and pd.GetVectors().GetName() == "velocity"
b = read(d + "/box.vtu")
assert b.GetNumberOfCells() == 12 and b.GetBounds() == (0.0, 1.0, 0.0, 2.0, 0.0, 3.0)
assert all(b.GetCellType(e) == vtk.VTK_LINE for e in range(12))
# VTK's Python has no .pvd reader (that is ParaView's vtkPVDReader): check every DataSet loads.
sets = ET.parse(d + "/all.pvd").getroot().findall("Collection/DataSet")
assert [float(s.get("timestep")) for s in sets] == [0.0, 0.0, 0.5]
for s in sets:
    assert read(os.path.join(d, s.get("file"))).GetNumberOfPoints() in (8, 1000)
print("ok")
)PY");
  const auto r =
      run_command("/usr/bin/python3 " + (dir / "check.py").string() + " " + dir.string(), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n") << r.err;
}

}  // namespace
}  // namespace granlab::io
