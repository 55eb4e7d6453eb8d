// The polar database of a finished survey (sas/io/polar_database.h): one polar per sea state on
// the survey's heading x speed grid, each cell the worst run over the realisations, made from the
// rows of report.csv (so a resumed, a merged and an uninterrupted survey give the same file).
#pragma once

#include <string>
#include <vector>

#include "sas/io/polar_database.h"
#include "sas/survey/case_context.h"
#include "sas/survey/survey_spec.h"
#include "survey_report.h"

namespace sas::cli {

struct PolarProvenanceInput {
  std::string command_line;
  std::string hydro_fingerprint;
};

/// `spec`'s axes must be strictly increasing (the survey command sorts them). A cell with a
/// missing row, or whose every realisation diverged, is NaN; a diverged realisation is left out
/// of the others' statistics (realisations_finished counts them) and a capsized one counts at
/// the angle of vanishing stability. Each cell also keeps the statistics of
/// sas/survey/cell_statistics.h: P(max roll > each of `exceedance_thresholds_deg`, increasing;
/// empty: the run threshold) and the earliest first exceedance of the run threshold.
io::PolarDatabase survey_polar_database(const survey::CaseContext& context,
                                        const survey::SurveySpec& spec,
                                        const std::vector<ReportRow>& rows,
                                        const PolarProvenanceInput& provenance,
                                        std::vector<double> exceedance_thresholds_deg = {});

}  // namespace sas::cli
