// Every link in README.md and docs/*.md leads somewhere: a relative file target exists
// (relative to the markdown file's folder, images too) and an anchor, in the same file or
// another markdown file, is one of that file's headings as GitHub slugs them. Web and mail
// links are not followed (the tests run offline).

#include "MarkdownLinks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using tessera::docs::MarkdownFile;
using tessera::docs::parseMarkdown;
using tessera::docs::slug;

namespace {

const fs::path kSourceDir{TESSERA_SOURCE_DIR};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> markdownFiles() {
  std::vector<fs::path> files{kSourceDir / "README.md"};
  for (const auto& entry : fs::directory_iterator(kSourceDir / "docs")) {
    if (entry.is_regular_file() && entry.path().extension() == ".md") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool isExternal(const std::string& target) {
  return target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0 || target.rfind("mailto:", 0) == 0;
}

// The anchors of every markdown file read so far, parsed once per file.
class AnchorCache {
 public:
  const MarkdownFile& of(const fs::path& file) {
    const std::string key = fs::weakly_canonical(file).string();
    auto found = files_.find(key);
    if (found == files_.end()) found = files_.emplace(key, parseMarkdown(readFile(file))).first;
    return found->second;
  }

 private:
  std::map<std::string, MarkdownFile> files_;
};

// Why one link does not resolve, or "" when it does.
std::string brokenReason(const fs::path& from, const std::string& target, AnchorCache& cache) {
  const std::size_t hash = target.find('#');
  const std::string pathPart = target.substr(0, hash);
  const std::string anchor = hash == std::string::npos ? "" : target.substr(hash + 1);
  const fs::path file = pathPart.empty() ? from : from.parent_path() / pathPart;
  if (!fs::exists(file)) return "no such file";
  if (anchor.empty()) return "";
  if (file.extension() != ".md") return "an anchor into a file that is not markdown";
  const auto& anchors = cache.of(file).anchors;
  if (anchors.count(anchor) == 0) return "no heading with that anchor in " + file.filename().string();
  return "";
}

}  // namespace

TEST(DocsSlug, LowercasesAndTurnsSpacesIntoHyphens) {
  EXPECT_EQ(slug("Baking a capture"), "baking-a-capture");
  EXPECT_EQ(slug("Two commands"), "two-commands");
}

TEST(DocsSlug, DropsPunctuationButKeepsHyphensAndUnderscores) {
  EXPECT_EQ(slug("The blend's surface"), "the-blends-surface");
  EXPECT_EQ(slug("Photos at different exposures, and three views blended"),
            "photos-at-different-exposures-and-three-views-blended");
  EXPECT_EQ(slug("At an input camera, its photo (epipole consistency)"),
            "at-an-input-camera-its-photo-epipole-consistency");
  EXPECT_EQ(slug("snake_case and kebab-case"), "snake_case-and-kebab-case");
  EXPECT_EQ(slug("The scene package (`.tpk`), version 1.2"), "the-scene-package-tpk-version-12");
}

TEST(DocsSlug, KeepsEverySpaceAsItsOwnHyphen) {
  EXPECT_EQ(slug("a - b"), "a---b");
  EXPECT_EQ(slug("Speed: 4 layers & more"), "speed-4-layers--more");
}

TEST(DocsSlug, DropsNonLetterSymbolsBeyondAscii) {
  EXPECT_EQ(slug("Capture — bake → view"), "capture--bake--view");
  EXPECT_EQ(slug("Café"), "café");
}

TEST(DocsParse, RepeatedHeadingsGetNumberedAnchors) {
  const MarkdownFile file = parseMarkdown("# Notes\n\n## Notes\n\n### Notes\n");
  EXPECT_EQ(file.anchors, (std::set<std::string>{"notes", "notes-1", "notes-2"}));
}

TEST(DocsParse, FindsLinksAndImagesWithTheirLines) {
  const MarkdownFile file = parseMarkdown(
      "Intro [one](a.md) and ![pic](images/p.png \"title\").\n"
      "A link whose text\nspans [two\nlines](b.md#x).\n");
  ASSERT_EQ(file.links.size(), 3u);
  EXPECT_EQ(file.links[0].target, "a.md");
  EXPECT_EQ(file.links[0].line, 1u);
  EXPECT_EQ(file.links[1].target, "images/p.png");
  EXPECT_EQ(file.links[2].target, "b.md#x");
  EXPECT_EQ(file.links[2].line, 4u);
}

TEST(DocsParse, SkipsCodeSpansAndFencedBlocks) {
  const MarkdownFile file = parseMarkdown(
      "Code `[no](nowhere.md)` and ``a ` [no](x.md)`` here, `split\nover [no](lines.md)` too.\n"
      "\n```sh\n[no](fenced.md)\n# not a heading\n```\n\n[yes](kept.md)\n");
  ASSERT_EQ(file.links.size(), 1u);
  EXPECT_EQ(file.links[0].target, "kept.md");
  EXPECT_EQ(file.anchors.count("not-a-heading"), 0u);
}

TEST(DocsLinks, TheDocsAreThere) {
  const auto files = markdownFiles();
  EXPECT_GE(files.size(), 2u) << "README.md and docs/*.md under " << kSourceDir;
  for (const auto& file : files) EXPECT_TRUE(fs::exists(file)) << file;
}

TEST(DocsLinks, EveryLinkAndAnchorResolves) {
  AnchorCache cache;
  std::ostringstream broken;
  std::size_t checked = 0;
  for (const auto& file : markdownFiles()) {
    for (const auto& link : cache.of(file).links) {
      if (isExternal(link.target)) continue;
      ++checked;
      const std::string reason = brokenReason(file, link.target, cache);
      if (!reason.empty()) {
        broken << "  " << fs::relative(file, kSourceDir).string() << ":" << link.line << ": (" << link.target
               << ") " << reason << "\n";
      }
    }
  }
  EXPECT_GT(checked, 0u);
  EXPECT_TRUE(broken.str().empty()) << "broken links:\n" << broken.str();
}
