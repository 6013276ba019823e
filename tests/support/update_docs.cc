// `make docs`: regenerates the settings reference blocks of docs/schema.md from the study types'
// schemas (engine/study/settings_reference.h). Usage: ew_update_docs docs/schema.md
#include <cstdio>
#include <exception>

#include "io/project.h"
#include "study/settings_reference.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s docs/schema.md\n", argv[0]);
    return 2;
  }
  try {
    const ew::SettingsReferenceUpdate u = ew::UpdateSettingsReference(ew::io::ReadTextFile(argv[1]));
    for (const auto& t : u.missing)
      std::fprintf(stderr, "%s: no block for study type \"%s\"; add its two markers where it belongs\n", argv[1], t.c_str());
    for (const auto& t : u.unknown)
      std::fprintf(stderr, "%s: a block for \"%s\", which is not a study type with settings\n", argv[1], t.c_str());
    if (!u.missing.empty() || !u.unknown.empty()) return 1;
    ew::io::WriteFileAtomic(argv[1], u.text);
    std::printf("%s: settings reference regenerated\n", argv[1]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
