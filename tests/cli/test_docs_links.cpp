// The documentation points only at what the repository holds: every link and image of README.md,
// docs/*.md and assets/cluster/README.md opens a file of the tree, and every repository path
// they name in code spans (`engine/...`, `scripts/...`) exists. A renamed source file or a figure
// removed would otherwise leave a page pointing at nothing, unnoticed until a reader follows it.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "cli_helpers.h"

using namespace clitest;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = CLOGBOX_SOURCE_DIR;

std::vector<fs::path> documents() {
  std::vector<fs::path> docs = {kRoot / "README.md", kRoot / "assets/cluster/README.md"};
  for (const auto& e : fs::directory_iterator(kRoot / "docs"))
    if (e.path().extension() == ".md") docs.push_back(e.path());
  return docs;
}

// Code blocks are skipped: they show commands and output, where a path may be one the command
// creates (`--out out/quickstart`).
std::string prose_of(const std::string& text) {
  std::string out;
  bool in_block = false;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    if (line.rfind("```", 0) == 0)
      in_block = !in_block;
    else if (!in_block)
      out += line + '\n';
    start = end + 1;
  }
  return out;
}

// The links of a page (its prose) that open nothing, relative to the page's folder; web links
// and anchors within the page are not files.
std::vector<std::string> broken_links(const std::string& prose, const fs::path& folder,
                                      int* checked) {
  static const std::regex link(R"(\]\(([^)\s]+)\))");
  std::vector<std::string> broken;
  for (std::sregex_iterator m(prose.begin(), prose.end(), link), end; m != end; ++m) {
    std::string target = (*m)[1];
    if (target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0 || target[0] == '#')
      continue;
    target = target.substr(0, target.find('#'));
    ++*checked;
    if (!fs::exists(folder / target)) broken.push_back(target);
  }
  return broken;
}

// The code spans of a page's prose that name a path in one of the tree's top folders, and that
// path is not in the tree.
std::vector<std::string> missing_paths(const std::string& prose, int* checked) {
  static const std::regex span(
      R"(`((?:engine|headless|viewer|tests|scripts|assets|bench|docs)/[A-Za-z0-9_./-]*)`)");
  std::vector<std::string> missing;
  for (std::sregex_iterator m(prose.begin(), prose.end(), span), end; m != end; ++m) {
    ++*checked;
    if (!fs::exists(kRoot / (*m)[1].str())) missing.push_back((*m)[1]);
  }
  return missing;
}

TEST(DocsLinks, EveryLinkAndImageOpensAFileOfTheRepository) {
  int checked = 0;
  for (const fs::path& doc : documents())
    for (const std::string& target :
         broken_links(prose_of(slurp(doc.string())), doc.parent_path(), &checked))
      ADD_FAILURE() << doc.lexically_relative(kRoot).string() << " links to " << target
                    << ", which is not there";
  EXPECT_GT(checked, 20) << "the pages' figures and cross-links were not found";
}

TEST(DocsLinks, EveryRepositoryPathInACodeSpanExists) {
  int checked = 0;
  for (const fs::path& doc : documents())
    for (const std::string& path : missing_paths(prose_of(slurp(doc.string())), &checked))
      ADD_FAILURE() << doc.lexically_relative(kRoot).string() << " names `" << path
                    << "`, which is not there";
  EXPECT_GT(checked, 50) << "the pages' source paths were not found";
}

// The checks on a made-up page: a figure that is there, one that is not, a web link, an anchor,
// a path in a code block (skipped) and two in the prose, one of them renamed away.
TEST(DocsLinks, AMadeUpPageGetsExactlyItsBrokenLinksAndPaths) {
  const std::string page =
      "![ok](images/figure1.png) ![gone](images/no_such_figure.png#x)\n"
      "[web](https://example.org/a.png) [here](#quick-start)\n"
      "```\n`engine/no_such_file.cpp` [block](nothing.md)\n```\n"
      "`engine/src/study.cpp` and `headless/no_such_command.cpp`, `OUT/<arm>/`\n";
  int links = 0, paths = 0;
  EXPECT_EQ(broken_links(prose_of(page), kRoot / "docs", &links),
            std::vector<std::string>{"images/no_such_figure.png"});
  EXPECT_EQ(links, 2);
  EXPECT_EQ(missing_paths(prose_of(page), &paths),
            std::vector<std::string>{"headless/no_such_command.cpp"});
  EXPECT_EQ(paths, 2);
}

}  // namespace
