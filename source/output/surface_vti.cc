#include <dualcontact/output/files.h>
#include <dualcontact/output/surface_vti.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <ostream>

namespace dualcontact
{
  std::string base64_encode(const unsigned char *data, const std::size_t size)
  {
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out((size + 2) / 3 * 4, '=');
    std::size_t i = 0, o = 0;
    for (; i + 3 <= size; i += 3, o += 4)
      {
        const std::uint32_t v = (std::uint32_t(data[i]) << 16) | (std::uint32_t(data[i + 1]) << 8) | data[i + 2];
        out[o]     = digits[(v >> 18) & 63];
        out[o + 1] = digits[(v >> 12) & 63];
        out[o + 2] = digits[(v >> 6) & 63];
        out[o + 3] = digits[v & 63];
      }
    if (i < size) // one or two bytes left: the rest of the quartet is '='
      {
        const std::uint32_t v = (std::uint32_t(data[i]) << 16) | (i + 1 < size ? std::uint32_t(data[i + 1]) << 8 : 0);
        out[o]     = digits[(v >> 18) & 63];
        out[o + 1] = digits[(v >> 12) & 63];
        if (i + 1 < size)
          out[o + 2] = digits[(v >> 6) & 63];
      }
    return out;
  }

  namespace
  {
    /**
     * One DataArray: the byte count (UInt64, the file's header_type) and
     * the values, interleaved by component, encoded as one base64 stream
     * as VTK reads an uncompressed binary array.
     */
    void write_array(std::ostream &out, const std::string &name,
                     const std::vector<const Vector<double> *> &components, const unsigned int n_cells)
    {
      const std::size_t      nc = components.size(), bytes = sizeof(double) * nc * n_cells;
      std::vector<unsigned char> block(sizeof(std::uint64_t) + bytes);
      const std::uint64_t    header = bytes;
      std::memcpy(block.data(), &header, sizeof(header));
      auto *values = reinterpret_cast<double *>(block.data() + sizeof(header));
      for (unsigned int k = 0; k < n_cells; ++k)
        for (std::size_t c = 0; c < nc; ++c)
          values[k * nc + c] = (*components[c])[k];
      out << "        <DataArray type=\"Float64\" Name=\"" << name << "\"";
      if (nc > 1)
        out << " NumberOfComponents=\"" << nc << "\"";
      out << " format=\"binary\">\n";
      // In pieces of whole byte triplets: the same stream as one encoding,
      // without a second copy of the array in memory.
      constexpr std::size_t piece = 3 << 16;
      for (std::size_t at = 0; at < block.size(); at += piece)
        out << base64_encode(block.data() + at, std::min(piece, block.size() - at));
      out << "\n        </DataArray>\n";
    }
  } // namespace

  void write_surface_vti(const std::string &path, const SurfaceGrid &grid,
                         const SurfaceScalarFields &fields, const SurfaceVectorFields &vectors)
  {
    const unsigned int m = grid.cells_per_side();
    const double       half = 0.5 * grid.side(), h = grid.cell_size();
    for ([[maybe_unused]] const auto &field : fields)
      AssertDimension(field.second->size(), grid.n_cells());
    write_file_atomically(path, [&](std::ostream &out) {
      out << std::setprecision(17);
      // Cell (i, j) of the grid is VTK's cell i + M j: x fastest, as ours.
      const std::string extent = "0 " + std::to_string(m) + " 0 " + std::to_string(m) + " 0 0";
      out << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
          << "  <ImageData WholeExtent=\"" << extent << "\" Origin=\"" << -half << " " << -half
          << " 0\" Spacing=\"" << h << " " << h << " " << h << "\">\n"
          << "    <Piece Extent=\"" << extent << "\">\n"
          << "      <CellData>\n";
      for (const auto &[name, values] : fields)
        write_array(out, name, {values}, grid.n_cells());
      for (const auto &[name, components] : vectors)
        write_array(out, name, {components[0], components[1], components[2]}, grid.n_cells());
      out << "      </CellData>\n    </Piece>\n  </ImageData>\n</VTKFile>\n";
    });
  }
} // namespace dualcontact
