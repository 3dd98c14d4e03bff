// sweep_test_study.h: the sweep study of the sweep's tests (tests/studies/sweep_test.cpp, the
// job; tests/app/sweep_parts_test.cpp, its parts folder): 18 points (2 x 3 x 3), chunks of 4, a
// limit.
#pragma once

namespace paa::testing {

inline constexpr const char* kSweepStudy = R"(
[controller]
force_ref = 400.0
hysteresis = 10.0

[test]
drive = "impact"
mass = 3.0
speed = 5.0

[sweep]
chunk_size = 4

[[sweep.parameter]]
name = "test.speed"
values = [3.0, 5.0]

[[sweep.parameter]]
name = "initial.pressure"
min = 2e5
max = 6e5
points = 3

[[sweep.parameter]]
name = "device.valve_area"
min = 1e-6
max = 5e-6
points = 3

[sweep.limits]
stroke_used = { max = 0.06 }
)";

}  // namespace paa::testing
