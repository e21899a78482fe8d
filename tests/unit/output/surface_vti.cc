// surface.vti, the half-space's fields: base64 as RFC 4648 gives it (its
// own test vectors, every padding case), then a file on a 3 x 2 grid read
// back: the geometry (extent, origin, spacing) and each array's byte count
// and values, cell (i, j) at VTK's index i + M j, a vector's components
// interleaved.

#include "../check.h"

#include <dualcontact/output/surface_vti.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

using namespace dualcontact;

namespace
{
  std::string encode(const std::string &s)
  {
    return base64_encode(reinterpret_cast<const unsigned char *>(s.data()), s.size());
  }

  /** The test's own decoder, written from the RFC, not from the encoder. */
  std::vector<unsigned char> decode(const std::string &text)
  {
    const std::string          digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::vector<unsigned char> out;
    unsigned int               bits = 0, n_bits = 0;
    for (const char c : text)
      {
        const auto v = digits.find(c);
        if (v == std::string::npos)
          continue; // '=' and line breaks
        bits = (bits << 6) | unsigned(v), n_bits += 6;
        if (n_bits >= 8)
          out.push_back((bits >> (n_bits - 8)) & 255), n_bits -= 8;
      }
    return out;
  }

  /** The values of the DataArray @p name, checking its header's byte count. */
  std::vector<double> array(const std::string &file, const std::string &name)
  {
    const std::regex found("Name=\"" + name + "\"[^>]*>\\s*([A-Za-z0-9+/=]+)\\s*</DataArray>");
    std::smatch      match;
    if (!std::regex_search(file, match, found))
      return {};
    const auto    bytes = decode(match[1]);
    std::uint64_t size  = 0;
    std::memcpy(&size, bytes.data(), sizeof(size));
    CHECK(size + sizeof(size) == bytes.size());
    std::vector<double> values(size / sizeof(double));
    std::memcpy(values.data(), bytes.data() + sizeof(size), size);
    return values;
  }
} // namespace

int main()
{
  CHECK(encode("") == "");
  CHECK(encode("f") == "Zg==");
  CHECK(encode("fo") == "Zm8=");
  CHECK(encode("foo") == "Zm9v");
  CHECK(encode("foob") == "Zm9vYg==");
  CHECK(encode("fooba") == "Zm9vYmE=");
  CHECK(encode("foobar") == "Zm9vYmFy");
  const std::string every_byte = [] {
    std::string s;
    for (int b = 0; b < 256; ++b)
      s += char(b);
    return s;
  }();
  const auto round_trip = decode(encode(every_byte));
  CHECK(std::string(round_trip.begin(), round_trip.end()) == every_byte);

  const SurfaceGrid grid(3., 3); // h = 1, centres at -1, 0, 1
  Vector<double>    p(9), ux(9), uy(9), uz(9);
  for (unsigned int j = 0; j < 3; ++j)
    for (unsigned int i = 0; i < 3; ++i)
      {
        const unsigned int k = grid.index(i, j);
        p[k] = 10 * j + i + 1. / 3, ux[k] = k, uy[k] = -double(k), uz[k] = 1e-300 * k;
      }
  write_surface_vti("surface_test.vti", grid, {{"pressure", &p}}, {{"displacement", {{&ux, &uy, &uz}}}});
  std::ifstream     in("surface_test.vti");
  std::stringstream text;
  text << in.rdbuf();
  const std::string file = text.str();
  CHECK(file.find("type=\"ImageData\"") != std::string::npos);
  CHECK(file.find("WholeExtent=\"0 3 0 3 0 0\"") != std::string::npos);
  CHECK(file.find("Origin=\"-1.5 -1.5 0\"") != std::string::npos);
  CHECK(file.find("Spacing=\"1 1 1\"") != std::string::npos);
  CHECK(file.find("NumberOfComponents=\"3\"") != std::string::npos);

  const auto pressure = array(file, "pressure");
  CHECK(pressure.size() == 9);
  for (unsigned int k = 0; k < pressure.size(); ++k)
    CHECK(pressure[k] == p[k]); // every bit kept
  CHECK(pressure.size() == 9 && pressure[grid.index(2, 1)] == 12 + 1. / 3);
  const auto displacement = array(file, "displacement");
  CHECK(displacement.size() == 27);
  for (unsigned int k = 0; k < 9 && displacement.size() == 27; ++k)
    CHECK(displacement[3 * k] == ux[k] && displacement[3 * k + 1] == uy[k] && displacement[3 * k + 2] == uz[k]);
  std::remove("surface_test.vti");
  return test::finish();
}
