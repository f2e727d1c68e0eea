// Preloaded into ParaView 5.11 (scripts/pvbatch): switches off expat's reparse deferral in every
// parser it creates. Deferral came with expat 2.6.0 and reached Debian 12 as a backport (libexpat1
// 2.5.0-1+deb12u2 on, CVE-2023-52425). ParaView 5.11's XML reader feeds expat up to
// <AppendedData ...> and stops there; with deferral expat has not yet handled that last tag, the
// reader goes on into the raw binary section and every frame fails with "not well-formed (invalid
// token)". VTK fixed its reader later (vtk issue 19258); Debian's ParaView 5.11 predates the fix,
// while its VTK 9.1 (python3-vtk9, the engine's writer) reads the same files fine.
// With an expat that has no deferral the lookup finds nothing and this changes nothing.
#include <dlfcn.h>

extern "C" {
using Parser = void*;
using SetDeferral = unsigned char (*)(Parser, unsigned char);

static Parser noDeferral(Parser parser) {
  static const auto set = reinterpret_cast<SetDeferral>(dlsym(RTLD_NEXT, "XML_SetReparseDeferralEnabled"));
  if (parser && set) set(parser, 0);
  return parser;
}

Parser XML_ParserCreate(const char* encoding) {
  static const auto real = reinterpret_cast<Parser (*)(const char*)>(dlsym(RTLD_NEXT, "XML_ParserCreate"));
  return noDeferral(real(encoding));
}

Parser XML_ParserCreateNS(const char* encoding, char separator) {
  static const auto real = reinterpret_cast<Parser (*)(const char*, char)>(dlsym(RTLD_NEXT, "XML_ParserCreateNS"));
  return noDeferral(real(encoding, separator));
}

Parser XML_ParserCreate_MM(const char* encoding, const void* memory, const char* separator) {
  static const auto real =
      reinterpret_cast<Parser (*)(const char*, const void*, const char*)>(dlsym(RTLD_NEXT, "XML_ParserCreate_MM"));
  return noDeferral(real(encoding, memory, separator));
}
}
