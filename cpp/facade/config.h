// Internal: SlamConfig <-> the bridge's ConfigFields (cpp/facade/config.cc).
#ifndef OCTOSLAM_FACADE_CONFIG_H
#define OCTOSLAM_FACADE_CONFIG_H

#include "internal.h"

namespace octoslam {
namespace facade {

bridge::ConfigFields toFields(const SlamConfig& c);
SlamConfig fromFields(const bridge::ConfigFields& f);

}  // namespace facade
}  // namespace octoslam

#endif  // OCTOSLAM_FACADE_CONFIG_H
