#include "sph/io/xdmf_writer.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sph/io/io_error.hpp"

namespace wec::sph::io {

namespace {
std::string hdf_item(const std::string& dims, const std::string& number_type, int precision,
                     const std::string& ref) {
  return fmt::format(
      "<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}</DataItem>",
      dims, number_type, precision, ref);
}

// A 2D vector field (n x 2) as an n x 3 XDMF function: JOIN(x, y, 0).
std::string padded_vector(std::size_t n, const std::string& ref) {
  std::string out = fmt::format(
      "<DataItem ItemType=\"Function\" Function=\"JOIN($0, $1, 0*$0)\" Dimensions=\"{} 3\">\n", n);
  for (int c = 0; c < 2; ++c) {
    out += fmt::format(
        "          <DataItem ItemType=\"HyperSlab\" Type=\"HyperSlab\" Dimensions=\"{} 1\">\n"
        "            <DataItem Dimensions=\"3 2\" Format=\"XML\">0 {} 1 1 {} 1</DataItem>\n"
        "            {}\n"
        "          </DataItem>\n",
        n, c, n, hdf_item(fmt::format("{} 2", n), "Float", 8, ref));
  }
  return out + "        </DataItem>";
}
}  // namespace

std::string xdmf_text(const std::string& h5_file_name, const std::vector<XdmfSnapshot>& snapshots) {
  std::string out =
      "<?xml version=\"1.0\" ?>\n"
      "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"2.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfSnapshot& s : snapshots) {
    const std::string ref = h5_file_name + ":" + s.group;
    const std::string vec_dims = fmt::format("{} {}", s.n, s.dim);
    const std::string scalar_dims = fmt::format("{}", s.n);
    out += fmt::format("    <Grid Name=\"{}\" GridType=\"Uniform\">\n", s.group);
    out += fmt::format("      <Time Value=\"{:.17g}\"/>\n", s.time);
    out += fmt::format(
        "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" "
        "NodesPerElement=\"1\"/>\n",
        s.n);
    out +=
        fmt::format("      <Geometry GeometryType=\"{}\">\n        {}\n      </Geometry>\n",
                    s.dim == 3 ? "XYZ" : "XY", hdf_item(vec_dims, "Float", 8, ref + "/position"));
    out += "      <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n        ";
    out += s.dim == 3 ? hdf_item(vec_dims, "Float", 8, ref + "/velocity")
                      : padded_vector(s.n, ref + "/velocity");
    out += "\n      </Attribute>\n";
    for (const char* name : {"density", "pressure"}) {
      out += fmt::format(
          "      <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          "        {}\n      </Attribute>\n",
          name, hdf_item(scalar_dims, "Float", 8, ref + "/" + name));
    }
    out += fmt::format(
        "      <Attribute Name=\"kind\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        "        {}\n      </Attribute>\n",
        hdf_item(scalar_dims, "Int", 4, ref + "/kind"));
    if (s.spacing)
      out += fmt::format(
          "      <Attribute Name=\"spacing\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          "        {}\n      </Attribute>\n",
          hdf_item(scalar_dims, "Float", 8, ref + "/spacing"));
    if (s.id)
      out += fmt::format(
          "      <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          "        {}\n      </Attribute>\n",
          hdf_item(scalar_dims, "Int", 8, ref + "/id"));
    out += "    </Grid>\n";
  }
  out += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return out;
}

void write_xdmf(const std::string& path, const std::string& h5_file_name,
                const std::vector<XdmfSnapshot>& snapshots) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    file << xdmf_text(h5_file_name, snapshots);
    file.flush();
    if (!file) throw IoError(tmp + ": cannot write the XDMF file");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw IoError(path + ": cannot rename the XDMF file into place: " + ec.message());
}

}  // namespace wec::sph::io
