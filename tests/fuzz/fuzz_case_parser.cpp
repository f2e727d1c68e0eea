// libFuzzer target for the case parser (io/case_file): any byte string must either parse into a
// case or raise a CaseError, never crash, hang, leak or trip a sanitizer; a case that parses must
// parse again from its own resolved TOML (what a checkpoint stores) to the same resolved text.
// Input: TOML text, optionally followed by a line "#--set" and one override per line.
// Built by the "fuzz" preset (CMakePresets.json), run by bench/fuzz_case_parser.sh.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "io/case_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (const auto split = input.find("\n#--set\n"); split != std::string_view::npos) {
    std::string_view rest = input.substr(split + 8);
    input = input.substr(0, split);
    while (!rest.empty()) {
      const auto nl = rest.find('\n');
      overrides.emplace_back(rest.substr(0, nl));
      rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    }
  }
  try {
    const sph::io::CaseFile c = sph::io::parseCase(input, "fuzz.toml", overrides);
    const sph::io::CaseFile again = sph::io::parseCase(c.resolvedToml, "fuzz-resolved.toml");
    if (again.resolvedToml != c.resolvedToml) std::abort();  // the round trip must be exact
  } catch (const sph::io::CaseError&) {
    // rejected with a message: fine
  }
  return 0;
}
