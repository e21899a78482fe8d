#include <dualcontact/output/summary_schema.h>

namespace dualcontact
{
  // Units: [L] length, [S] stress, forces [S L^2] (per unit thickness,
  // [S L], in plane strain), areas [L^2] ([L] in plane strain). The keys
  // themselves are declared by their writers; summary_schema() gathers them
  // (app/summary_keys.cc).

  const std::vector<SummarySection> &summary_sections()
  {
    static const std::vector<SummarySection> sections = {
      {"run", "what ran: the program, the scene and the models chosen in it"},
      {"mesh", "the discretisation: half-space grid or finite-element mesh"},
      {"solver", "how the iteration went"},
      {"solution", "the answer, in the conventions of doc/conventions.md (magnitudes positive)"},
      {"reference", "closed forms for the scene, where one applies, and the errors against them"},
      {"sweep", "a sweep's points (Loading/Sweep): how many, and the files that hold them"},
      {"timings", "wall times and memory (these differ from run to run; never compare them as results)"},
    };
    return sections;
  }

  const std::vector<std::pair<std::string, std::string>> &summary_warning_codes()
  {
    static const std::vector<std::pair<std::string, std::string>> codes = {
      {"contact_at_grid_edge", "the contact reaches the edge of the half-space grid: the answer is cut"},
      {"contact_at_surface_edge", "the contact reaches the edge of the FEM candidate surface S_c: the answer is cut (not where the stamp's own face ends first, as at a flat punch's rim)"},
      {"contact_below_resolution", "the stamp presses in, but no surface point is in contact: the contact is smaller than the cells"},
      {"coarse_contact", "the contact covers so few points (a radius under two cells) that its error is large"},
      {"locking_risk", "degree-1 elements near nu = 0.5 lock: the force comes out too high"},
      {"coarse_tolerance", "an absolute tolerance large against the pressure's scale"},
      {"stamp_out_of_reach", "no surface point is within the stamp's reach at this depth: no contact, zero force"},
      {"output_incomplete", "a result file could not be written whole; the message names it"},
    };
    return codes;
  }

  void print_summary_schema(std::ostream &out)
  {
    for (const auto &section : summary_sections())
      {
        out << "### " << section.name << "\n\n" << section.meaning << ".\n\n";
        out << "| key | unit | meaning |\n|---|---|---|\n";
        for (const auto &k : summary_schema())
          if (k.section == section.name)
            out << "| `" << k.key << "` | " << k.unit << " | " << k.meaning << " |\n";
        out << "\n";
      }
    out << "### warnings\n\nA list of objects {\"code\": ..., \"message\": ...}; the codes:\n\n"
        << "| code | meaning |\n|---|---|\n";
    for (const auto &[code, meaning] : summary_warning_codes())
      out << "| `" << code << "` | " << meaning << " |\n";
  }
} // namespace dualcontact
