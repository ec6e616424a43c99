// tsep_make_cad_fixture NAME OUT: writes one of the test CAD files of cad_fixtures.hpp, so that
// the command-line tests (tests/cli) can check STEP and BREP input on files made at test time.
#include <cstdio>
#include <cstring>
#include <string>

#include "cad_fixtures.hpp"

namespace t = tsep::occt::testing;

int main(int argc, char** argv) {
  struct Entry {
    const char* name;
    void (*write)(const std::string&);
  };
  static const Entry kFixtures[] = {
      {"peg_in_blind_hole", &t::write_peg_in_blind_hole},
      {"peg_through_plate", &t::write_peg_through_plate},
      {"slanted_peg_through_plate", &t::write_slanted_peg_through_plate},
      {"rivet_in_plate", &t::write_rivet_in_plate},
      {"boss_under_cover", &t::write_boss_under_cover},
      {"nested_rack_in_inches", &t::write_nested_rack_in_inches},
      {"overlapping_pair", &t::write_overlapping_pair},
      {"shell_only", &t::write_shell_only},
      {"brep_pair", &t::write_brep_pair},
  };
  if (argc == 3) {
    for (const Entry& e : kFixtures) {
      if (std::strcmp(argv[1], e.name) == 0) {
        e.write(argv[2]);
        return 0;
      }
    }
  }
  std::fprintf(stderr, "usage: tsep_make_cad_fixture NAME OUT; NAME one of:");
  for (const Entry& e : kFixtures) std::fprintf(stderr, " %s", e.name);
  std::fprintf(stderr, "\n");
  return 64;
}
