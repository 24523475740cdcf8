// The JSON of every result besides the loops report (report.hpp): simplify, classify (both
// classifiers) and features. The CLI writes them; the Python module returns them as dicts.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "htloops/algorithms/features.hpp"
#include "htloops/algorithms/simplify.hpp"
#include "htloops/algorithms/simplify_iso.hpp"
#include "htloops/algorithms/voxel_pass.hpp"
#include "htloops/dls/detect.hpp"
#include "htloops/grid/label_repair.hpp"
#include "htloops/algorithms/classify.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

// `htloops simplify --json`: input and output (paths, sizes, genus per component), every
// removal and refusal, the loops kept, the rounds, notes and seconds.
nlohmann::json simplify_json(const Surface& input, const SimplifyResult& result,
                             const std::string& input_path, const std::string& output_path,
                             const std::string& engine, double total_seconds);

// The simplify report's "volume" object (--write-volume): the path, the voxel type, the
// values given to flipped points, how many points flipped each way and per removal (same
// order as "removed"), and the written volume's iso-surface genus per component; "partial"
// when some removals could not be carried into the grid ("dropped_removals", their indices
// in "removed", and "dropped_reason", why the first was not).
nlohmann::json label_repair_json(const LabelRepairResult& repair, const std::string& path);

// simplify's "voxel_pass" object: what the pass on a volume input removed before surgery
// (the report's "input" is then the iso-surface the pass left).
nlohmann::json voxel_pass_json(const VoxelPassResult& pass);

// `htloops simplify VOLUME --iso T --json`: simplify_json of the surface surgery started
// from, with "voxel_pass" and, when a label map was made, "volume" (at `label_map_path`,
// empty when it is not written to a file); each null when absent.
nlohmann::json simplify_iso_json(const IsoSimplifyResult& run, const std::string& input_path,
                                 const std::string& output_path, const std::string& label_map_path,
                                 const std::string& engine, double total_seconds);

// `htloops classify --json`: per given loop (same order) its kind, component, whether it is
// null-homologous and its parts in the reference's basis.
nlohmann::json classify_json(const std::string& mesh_path, const std::string& engine,
                             const std::vector<LoopClass>& classes,
                             const std::vector<std::vector<Index>>& loops);

// `htloops classify --engine dls --json`: the core graphs and each loop's linking numbers.
nlohmann::json dls_classify_json(const std::string& mesh_path,
                                 const std::vector<dls::CoreGraphs>& graphs,
                                 const std::vector<dls::DlsLoopClass>& classes,
                                 const std::vector<std::vector<Index>>& loops);

// `htloops features --json`: per feature its loop, kind, area, sweep radii and faces, and
// the loops themselves.
nlohmann::json features_json(const Surface& surface, const std::string& mesh_path,
                             const std::string& engine, double ratio, const FeatureSet& features,
                             const std::vector<Loop>& loops);

}  // namespace htloops
