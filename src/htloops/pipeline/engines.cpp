#include "htloops/pipeline/engines.hpp"

#include "htloops/core/errors.hpp"

namespace htloops {

const char* engine_name(Engine e) {
  switch (e) {
    case Engine::Hantun: return "hantun";
    case Engine::Linking: return "linking";
    case Engine::Dls: return "dls";
  }
  return "?";
}

Engine parse_engine(const std::string& name) {
  if (name == "hantun") return Engine::Hantun;
  if (name == "linking") return Engine::Linking;
  if (name == "dls") return Engine::Dls;
  throw Error(ErrorKind::Usage, "unknown engine '" + name + "' (hantun, linking or dls)");
}

ComponentLoops compute_component(const Surface& surface, Index component, const std::string& name,
                                 const EngineOptions& options) {
  if (options.engine == Engine::Hantun)
    return compute_component_hantun(surface, component, name, options.hantun);
  if (options.engine == Engine::Dls)
    throw Error(ErrorKind::Usage, name + ": the dls engine is not available here");
  LinkingOptions lo = options.linking;
  lo.hantun = options.hantun;
  return compute_component_linking(surface, component, name, lo);
}

LoopSet compute_loops(const Surface& surface, const std::string& name,
                      const EngineOptions& options) {
  if (options.engine == Engine::Dls)
    throw Error(ErrorKind::Usage, name + ": the dls engine is not available here");
  return each_component(static_cast<Index>(surface.components.size()),
                        [&](Index c) { return compute_component(surface, c, name, options); });
}

}  // namespace htloops
