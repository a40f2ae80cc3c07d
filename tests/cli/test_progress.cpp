// The progress line of `clogbox batch` (headless/progress.cpp): counts, rate, ETA, the bar, and
// the plain-line mode used when stderr is not a terminal.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "progress.h"

using clogbox::cli::Progress;

TEST(Progress, LineShowsCountsRateAndEta) {
  const std::string l = Progress::line(25, 100, 2.5, 10, 20);
  EXPECT_NE(l.find("[#####...............] "), std::string::npos) << l;
  EXPECT_NE(l.find("25/100 runs (25%)"), std::string::npos) << l;
  EXPECT_NE(l.find("2.50 runs/s"), std::string::npos) << l;
  EXPECT_NE(l.find("ETA 30.0 s"), std::string::npos) << l;                // 75 runs at 2.5 runs/s
  EXPECT_EQ(Progress::line(1, 2, 0, 0, 0).find('['), std::string::npos);  // no bar
  EXPECT_NE(Progress::line(1, 2, 0, 0, 0).find("ETA ?"), std::string::npos);  // no rate yet
}

TEST(Progress, DurationsReadAsTime) {
  EXPECT_EQ(Progress::format_duration(4.25), "4.2 s");
  EXPECT_EQ(Progress::format_duration(200), "3 min 20 s");
  EXPECT_EQ(Progress::format_duration(7500), "2 h 05 min");
}

TEST(Progress, PlainLinesWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p(5, 25, /*quiet=*/false, f);
    for (int i = 0; i < 20; ++i) p.tick();
    p.finish();
  }
  std::rewind(f);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) text += buf;
  std::fclose(f);
  EXPECT_EQ(text.find('\r'), std::string::npos);  // no redraws in a log file
  EXPECT_NE(text.find("20 of 25 runs to do (5 already done)"), std::string::npos) << text;
  EXPECT_NE(text.find("25/25 runs (100%)"), std::string::npos) << text;
  // One line per tenth of the work at most (plus the first), not one per run.
  int lines = 0;
  for (char c : text) lines += c == '\n';
  EXPECT_LE(lines, 12);
  EXPECT_GE(lines, 3);
}

TEST(Progress, QuietPrintsNothing) {
  std::FILE* f = std::tmpfile();
  {
    Progress p(0, 3, /*quiet=*/true, f);
    p.tick();
    p.finish();
  }
  EXPECT_EQ(std::ftell(f), 0);
  std::fclose(f);
}
