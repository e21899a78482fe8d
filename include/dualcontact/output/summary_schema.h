#pragma once

/**
 * @file
 * @brief The schema of summary.json: every key the program may write, the
 * section it is written in, its unit and its meaning. Each writer declares
 * its own keys (Postprocessor::keys(), the engines' *_summary_keys(), the
 * run record); summary_schema() gathers them (app/summary_keys.cc). It
 * serves the writer (which nests the keys by section and refuses a key no
 * one declared) and the document (`dualcontact --summary-schema` prints it
 * as the tables of doc/summary.md, which a test holds equal).
 */

#include <ostream>
#include <string>
#include <vector>

namespace dualcontact
{
  struct SummaryKey
  {
    std::string key;     ///< unique over all sections, so tools may use it alone
    std::string section; ///< run, mesh, solver, solution, reference, timings
    std::string unit;    ///< [L], [S], [S L^2], [-], [s], [MB], or text, bool, count
    std::string meaning;
  };

  struct SummarySection
  {
    std::string name;
    std::string meaning;
  };

  /** @brief The sections, in the order summary.json writes them. */
  const std::vector<SummarySection> &summary_sections();

  /**
   * @brief Every key, section by section, in the order summary.json writes
   * them: the run record's, the engines', then each postprocessor's.
   */
  const std::vector<SummaryKey> &summary_schema();

  /** @brief The warning codes summary.json's "warnings" may carry, with their meaning. */
  const std::vector<std::pair<std::string, std::string>> &summary_warning_codes();

  /** @brief The schema as the Markdown tables of doc/summary.md. */
  void print_summary_schema(std::ostream &out);
} // namespace dualcontact
