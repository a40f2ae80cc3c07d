// Fuzzing the file and list parsers with generated malformed inputs: random bytes, truncations,
// wrong types, extreme numbers, deep nesting. Each input is either accepted or refused with the
// parser's own error type and a one-line message; nothing crashes, hangs or throws anything else.
// Seeded (CLOGBOX_FUZZ_SEED overrides the seed), so a failure can be replayed.
#include <gtest/gtest.h>

#include "fuzz_generators.h"

using namespace clogbox;
using namespace clogbox::fuzz;

TEST(Fuzz, ConfigFilesAreAcceptedOrRefusedInOneLine) {
  Gen g(seed());
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::string text = config_text(g);
    try {
      const Config c = config_from_json(text, "fuzz.json");
      ++accepted;
      (void)validate(c);
      // What was accepted writes back and reads back the same.
      EXPECT_EQ(config_to_json(config_from_json(config_to_json(c), "again.json")),
                config_to_json(c));
    } catch (const ConfigFileError& e) {
      EXPECT_TRUE(one_line(e.what())) << "input #" << i;
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.json: ", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "input #" << i << " threw " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_GT(accepted, 0);  // the generator also makes valid files
}

TEST(Fuzz, JournalLinesAreAcceptedOrRefusedInOneLine) {
  Gen g(seed() + 1);
  Config config;
  config.grains = 100;
  int accepted = 0;
  for (int i = 0; i < 4000; ++i) {
    const std::string line = journal_line(g);
    try {
      const JournalRecord r = parse_journal_record(line);
      ++accepted;
      // Accepted lines round-trip exactly and pass (or fail cleanly) the batch's checks.
      std::string again = format_journal_record(r);
      again.pop_back();
      EXPECT_EQ(format_journal_record(parse_journal_record(again)), format_journal_record(r));
      try {
        check_journal_record(r, &config);
      } catch (const JournalError& e) {
        EXPECT_TRUE(one_line(e.what()));
      }
    } catch (const JournalError& e) {
      EXPECT_TRUE(one_line(e.what())) << "line #" << i;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "line #" << i << " threw " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_GT(accepted, 0);
}

TEST(Fuzz, JournalFilesAreReadOrRefusedNamingTheLine) {
  Gen g(seed() + 2);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("clogbox_fuzz_journal_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/runs.csv";
  Config config;
  config.grains = 100;
  for (int i = 0; i < 300; ++i) {
    std::string text = g.chance(0.9) ? journal_header() : g.bytes(50);
    for (size_t k = 0, n = g.below(8); k < n; ++k) {
      std::string line =
          g.chance(0.5) ? format_journal_record(plausible_record(g)) : journal_line(g) + "\n";
      text += line;
    }
    if (g.chance(0.3)) text = text.substr(0, g.below(text.size() + 1));  // torn
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    try {
      (void)read_journal(path, g.chance(0.5) ? &config : nullptr);
    } catch (const JournalError& e) {
      EXPECT_TRUE(one_line(e.what())) << "file #" << i;
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "file #" << i << " threw " << typeid(e).name() << ": " << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(Fuzz, SweepListsAreAcceptedOrRefusedInOneLine) {
  Gen g(seed() + 3);
  for (int i = 0; i < 3000; ++i) {
    std::string text;
    for (size_t k = 0, n = 1 + g.below(4); k < n; ++k) {
      if (k) text += ',';
      text += g.nasty();
      if (g.chance(0.3)) {  // start:stop:step
        for (int part = 0; part < 2; ++part) {
          text += ':';
          text += g.nasty();
        }
      }
    }
    for (int which = 0; which < 3; ++which) {
      try {
        if (which == 0) (void)parse_shape_list(text);
        if (which == 1) (void)parse_aperture_list(text);
        if (which == 2) (void)parse_shard(text);
      } catch (const std::invalid_argument& e) {
        EXPECT_TRUE(one_line(e.what())) << "list #" << i;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "list #" << i << " threw " << typeid(e).name() << ": " << e.what();
      }
    }
  }
}
