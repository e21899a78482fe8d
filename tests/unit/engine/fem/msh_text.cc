// The .msh look-ahead: a sound file of either format passes; a version
// deal.II's reader does not know, a binary file, counts larger than the
// file (which that reader would reserve memory for), a NaN coordinate and
// a file cut short are named with their line.

#include <dualcontact/engine/fem/msh_text.h>

#include "../../check.h"

#include <fstream>
#include <sstream>

using namespace dualcontact;

namespace
{
  bool says(const std::string &problem, const std::string &words)
  {
    const bool ok = problem.find(words) != std::string::npos;
    if (!ok)
      std::cout << "  got: " << problem << std::endl;
    return ok;
  }

  const std::string v2 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n"
                         "$EndNodes\n$Elements\n1\n1 2 2 1 1 1 2 3\n$EndElements\n";
  const std::string v4 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n"
                         "0 0 0\n1 0 0\n0 1 0\n$EndNodes\n$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 3\n$EndElements\n";

  std::string replaced(std::string text, const std::string &from, const std::string &to)
  {
    text.replace(text.find(from), from.size(), to);
    return text;
  }
} // namespace

int main()
{
  CHECK(msh_text_problem(v2).empty());
  CHECK(msh_text_problem(v4).empty());
  std::ifstream      file(std::string(DUALCONTACT_SOURCE_DIR) + "/prm/meshes/plate_with_hole.msh");
  std::ostringstream plate;
  plate << file.rdbuf();
  CHECK(msh_text_problem(plate.str()).empty());

  CHECK(says(msh_text_problem(replaced(v2, "2.2 0 8", "5.0 0 8")), "line 2: format version 5.0"));
  CHECK(says(msh_text_problem(replaced(v2, "2.2 0 8", "2.2 1 8")), "binary"));
  CHECK(says(msh_text_problem(replaced(v2, "$Nodes\n3\n", "$Nodes\n99999999999\n")), "line 5"));
  CHECK(says(msh_text_problem(replaced(v2, "$Nodes\n3\n", "$Nodes\n-3\n")), "not a whole number"));
  CHECK(says(msh_text_problem(replaced(v2, "2 1 0 0", "2 nan 0 0")), "line 7: the node coordinate 'nan'"));
  CHECK(says(msh_text_problem(replaced(v2, "2 1 0 0", "2 1e999 0 0")), "not a finite number"));
  CHECK(says(msh_text_problem(replaced(v2, "$Elements\n1\n", "$Elements\n4000000000\n")), "elements"));
  CHECK(says(msh_text_problem(v2.substr(0, 40)), "no $Nodes"));
  CHECK(says(msh_text_problem(v2.substr(0, 50)), "line 5: the file declares 3 nodes but has fewer lines"));
  CHECK(says(msh_text_problem(replaced(v4, "1 3 1 3", "1 300000000 1 3")), "line 5"));
  CHECK(says(msh_text_problem(replaced(v4, "0 1 0\n$EndNodes", "0 nan 0\n$EndNodes")), "'nan'"));
  CHECK(says(msh_text_problem("hello\n"), "$MeshFormat"));
  return test::finish();
}
