#include <dualcontact/engine/engine.h>
#include <dualcontact/output/summary_schema.h>
#include <dualcontact/postprocess/postprocessor.h>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace dualcontact
{
  namespace
  {
    /** What the program writes of itself and of a run that ended early (app/run_scene.cc, app/failure_record.cc). */
    std::vector<SummaryKey> run_record_keys()
    {
      return {
          {"version", "run", "text", "dualcontact's version"},
          {"git_revision", "run", "text", "the source revision built, or \"unknown\""},
          {"dealii_version", "run", "text", "deal.II's version"},
          {"trilinos_version", "run", "text", "Trilinos' version"},
          {"command_line", "run", "text", "the command as typed"},
          {"scene_file", "run", "text", "the scene file's absolute path"},
          {"exit_status", "solver", "count", "the exit status of a run that ended before its solve or inside a library (2 bad input, 7 out of memory, 1 a library's exit; README's table)"},
          {"error", "solver", "text", "the message of a run that ended before its solve or inside a library"},
      };
    }
  } // namespace

  // The schema is assembled here, where every writer is known: the run
  // record, the engines and each postprocessor declare the keys they write.
  const std::vector<SummaryKey> &summary_schema()
  {
    static const std::vector<SummaryKey> schema = [] {
      std::vector<SummaryKey> keys = run_record_keys();
      for (const auto &part : {fem_summary_keys(), halfspace_summary_keys()})
        keys.insert(keys.end(), part.begin(), part.end());
      for (const auto &postprocessor : make_postprocessors())
        {
          const std::vector<SummaryKey> part = postprocessor->keys();
          keys.insert(keys.end(), part.begin(), part.end());
        }
      std::set<std::string> seen;
      for (const auto &k : keys)
        if (!seen.insert(k.key).second)
          throw std::logic_error("summary key '" + k.key + "' is declared twice");
      // Section by section, in the order summary.json writes them; within
      // one, in the order the writers declare them.
      const auto &sections = summary_sections();
      const auto  rank     = [&](const SummaryKey &k) {
        return std::find_if(sections.begin(), sections.end(), [&](const SummarySection &s) { return s.name == k.section; }) -
               sections.begin();
      };
      std::stable_sort(keys.begin(), keys.end(),
                       [&](const SummaryKey &a, const SummaryKey &b) { return rank(a) < rank(b); });
      return keys;
    }();
    return schema;
  }
} // namespace dualcontact
