// libFuzzer target: PlanFromJson on arbitrary text.  A plan must either load
// or be rejected with a PlanError; a loaded plan must write back to JSON
// that loads again and writes the same text (the format is a fixed point
// after one round trip).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vigil/plan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vigil::Plan plan;
  try {
    plan = vigil::PlanFromJson(text, "fuzz.json");
  } catch (const vigil::PlanError& error) {
    const std::string message = error.what();
    if (message.empty()) std::abort();
    for (const char c : message) {
      const auto byte = static_cast<unsigned char>(c);
      // One printable line: no C0 control (newline included), no DEL.
      if (byte < 0x20 || byte == 0x7f) std::abort();
    }
    return 0;
  }
  const std::string once = vigil::PlanToJson(plan);
  try {
    const std::string twice =
        vigil::PlanToJson(vigil::PlanFromJson(once, "round-trip.json"));
    if (twice != once) std::abort();
  } catch (const vigil::PlanError&) {
    std::abort();  // what the library wrote, it must read
  }
  return 0;
}
