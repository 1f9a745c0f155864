// Study results as files: sensitivity JSON/CSV, tolerance JSON, scan CSV.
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

}  // namespace slasim::io
