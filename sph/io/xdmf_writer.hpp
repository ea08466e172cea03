#pragma once
// DIR/run.xmf: an XDMF 2 temporal collection over the snapshots in run.h5, so ParaView (Xdmf
// reader) shows the particles as a time series. Points are Polyvertex; 2D geometry is XY, and a
// 2D velocity is padded with a zero third component (ParaView needs 3 for glyphs).
#include <cstddef>
#include <string>
#include <vector>

namespace wec::sph::io {

struct XdmfSnapshot {
  std::string group;  // HDF5 path, e.g. "/snapshots/000003"
  double time = 0;
  std::size_t n = 0;
  int dim = 2;
  bool spacing = false;  // the snapshot has each particle's spacing (dataset `spacing`)
  bool id = false;       // and each particle's id (dataset `id`, int64)
};

std::string xdmf_text(const std::string& h5_file_name, const std::vector<XdmfSnapshot>& snapshots);
// Writes xdmf_text to `path` through a temporary file and a rename (never half a file).
void write_xdmf(const std::string& path, const std::string& h5_file_name,
                const std::vector<XdmfSnapshot>& snapshots);

}  // namespace wec::sph::io
