// chunk_fuzz.cpp: libFuzzer target for the reader of a sweep's part files
// (studies/sweep_part.h check_part, split_csv_line). Any input must get a verdict, never a
// crash; an accepted part has exactly the expected rows, each as wide as the header, with the
// chunk's own point numbers and inputs.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/text.h"
#include "studies/sweep_part.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  paa::ExpectedPart expected;
  expected.header_line = "point,test.speed,status,peak_force,steps";
  expected.first_point = 0;
  expected.inputs = {{"3"}, {"5"}};
  std::vector<std::vector<std::string>> rows;
  if (paa::check_part(text, expected, &rows).empty()) {
    if (rows.size() != 2) __builtin_trap();
    for (size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].size() != 5 || rows[i][0] != std::to_string(i) ||
          rows[i][1] != expected.inputs[i][0])
        __builtin_trap();
    }
  }
  std::vector<std::string> cells;
  paa::split_csv_line(text, &cells);
  return 0;
}
