// Study results as files: sensitivity JSON/CSV, tolerance JSON, scan CSV/JSON.
#pragma once

#include <string>

#include "slasim/studies.hpp"

namespace slasim::io {

std::string sensitivityJson(const Design& design, const Sensitivity& s);
std::string sensitivityCsv(const Design& design, const Sensitivity& s);
std::string toleranceJson(const Design& design, const std::vector<StatisticRef>& statistics, const ToleranceSpec& spec,
                          double tolerance, const ToleranceResult& r);
std::string scanCsv(const Design& design, const std::vector<StatisticRef>& statistics, const std::string& coordinate,
                    const std::vector<ScanRow>& rows);
// Every row, the ones that cannot be evaluated with their reason and null statistics.
std::string scanJson(const Design& design, const std::vector<StatisticRef>& statistics, const std::string& coordinate,
                     const std::vector<ScanRow>& rows);

}  // namespace slasim::io
