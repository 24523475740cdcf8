// `htloops classify --engine dls`: detection by linking numbers with core-graph knots.
#pragma once

#include <string>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/mesh/surface.hpp"

int run_classify_dls(const htloops::Surface& surface, const std::string& mesh_path,
                     const std::string& loops_path, const std::string& json_path,
                     const std::vector<std::vector<htloops::Index>>& loops);
