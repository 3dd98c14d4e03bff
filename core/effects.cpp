#include "core/effects.h"

#include <algorithm>
#include <string>

#include "core/check.h"

namespace paa {

namespace {

// The table's own rules, checked where it is compiled: every parameter names an effect of
// kEffects, each effect's parameters stand side by side and in kEffects order, and every
// effect has at least one.
constexpr bool table_is_consistent() {
  int next = 0;
  for (int e = 0; e < kEffectCount; ++e) {
    const ParameterSpan span = effect_parameters(e);
    if (span.first != next || span.count < 1) return false;
    if (kEffects[e].starts < 0 || kEffects[e].starts > kMaxEffectStarts) return false;
    next += span.count;
  }
  return next == kEffectParameterCount;
}
static_assert(table_is_consistent(),
              "kEffectParameters must list each effect's parameters "
              "side by side, in the order of kEffects");

}  // namespace

int find_effect_parameter(std::string_view key) {
  const size_t dot = key.find('.');
  if (dot == std::string_view::npos) return -1;
  for (int i = 0; i < kEffectParameterCount; ++i) {
    if (key.substr(0, dot) == kEffectParameters[i].effect &&
        key.substr(dot + 1) == kEffectParameters[i].name)
      return i;
  }
  return -1;
}

void EffectValues::set(int index, double value) {
  PAA_CHECK(index >= 0 && index < kEffectParameterCount, "an effect parameter index in range");
  values_[index] = value;
}

bool EffectValues::active(int e) const {
  const ParameterSpan span = effect_parameters(e);
  bool any = false;
  for (int i = span.first; i < span.first + span.count; ++i) {
    if (kEffectParameters[i].needed && values_[i] == 0.0) return false;
    any = any || values_[i] != 0.0;
  }
  return any;
}

bool EffectValues::given(int e) const {
  const ParameterSpan span = effect_parameters(e);
  for (int i = span.first; i < span.first + span.count; ++i)
    if (values_[i] != 0.0) return true;
  return false;
}

bool EffectValues::any() const {
  return std::any_of(values_.begin(), values_.end(), [](double v) { return v != 0.0; });
}

double fit_size(const FitSize& size, const SizeReferences& r) {
  double reference = 1.0;
  switch (size.reference) {
    case SizeReference::kAbsolute:
      return std::min(size.cap, size.factor);
    case SizeReference::kValveArea:
      reference = r.valve_area;
      break;
    case SizeReference::kVolumeC0:
      reference = r.volume_C0;
      break;
    case SizeReference::kVolumeD0:
      reference = r.volume_D0;
      break;
    case SizeReference::kDuration:
      reference = r.duration;
      break;
    case SizeReference::kFriction:
      reference = r.friction;
      break;
  }
  return std::min(size.cap, size.factor * reference);
}

}  // namespace paa
