#pragma once

// What the docs test reads from a markdown file: its links (outside code spans and fenced
// code blocks) and the GitHub-style anchors of its headings. A link's target is checked
// against files on disk and against these anchors by DocsLinksTest.cpp.

#include <cstddef>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace tessera::docs {

struct Link {
  std::size_t line = 0;  // 1-based line of the target's opening parenthesis
  std::string target;
};

struct MarkdownFile {
  std::vector<Link> links;
  std::set<std::string> anchors;
};

// UTF-8 -> code points; a malformed byte reads as itself.
inline std::vector<char32_t> decodeUtf8(const std::string& text) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 1;
    if (i + length > text.size()) length = 1;
    char32_t cp = length == 1 ? c : length == 2 ? (c & 0x1F) : length == 3 ? (c & 0x0F) : (c & 0x07);
    for (std::size_t k = 1; k < length; ++k) cp = (cp << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
    out.push_back(cp);
    i += length;
  }
  return out;
}

inline void appendUtf8(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// GitHub keeps letters, digits, '_' , '-' and spaces of a heading; of what lies beyond ASCII
// only the Latin letters are kept here (the docs use no other script), so dashes, arrows and
// math signs drop out as they do on GitHub.
inline bool keptInSlug(char32_t cp) {
  if (cp < 0x80) {
    return (cp >= 'a' && cp <= 'z') || (cp >= '0' && cp <= '9') || cp == '_' || cp == '-' || cp == ' ';
  }
  return cp >= 0xC0 && cp <= 0x24F && cp != 0xD7 && cp != 0xF7;
}

inline char32_t lowerLatin(char32_t cp) {
  if (cp >= 'A' && cp <= 'Z') return cp + ('a' - 'A');
  if (cp >= 0xC0 && cp <= 0xDE && cp != 0xD7) return cp + 0x20;
  return cp;
}

// A heading's anchor as GitHub writes it, before the -1, -2 of duplicates: lowercase, every
// character but letters, digits, '-' and '_' dropped, every space a '-'.
inline std::string slug(const std::string& heading) {
  std::string out;
  for (char32_t cp : decodeUtf8(heading)) {
    cp = lowerLatin(cp);
    if (!keptInSlug(cp)) continue;
    appendUtf8(out, cp == ' ' ? U'-' : cp);
  }
  return out;
}

// A line that opens or closes a fenced code block: up to 3 spaces, then ``` or ~~~.
inline bool isFence(const std::string& line) {
  const std::size_t start = line.find_first_not_of(' ');
  if (start == std::string::npos || start > 3) return false;
  return line.compare(start, 3, "```") == 0 || line.compare(start, 3, "~~~") == 0;
}

// The heading text of an ATX heading line ("## Text ##"), or "" when it is none.
inline std::string headingText(const std::string& line) {
  std::size_t hashes = 0;
  while (hashes < line.size() && line[hashes] == '#') ++hashes;
  if (hashes == 0 || hashes > 6 || hashes >= line.size() || line[hashes] != ' ') return "";
  std::string text = line.substr(hashes + 1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '#')) text.pop_back();
  while (!text.empty() && text.front() == ' ') text.erase(text.begin());
  return text;
}

// Blanks out code spans (a run of N backticks up to the next run of exactly N) so that what
// they quote is not read as a link; an unclosed run is literal text, as in CommonMark.
inline std::string blankCodeSpans(std::string text) {
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] != '`') {
      ++i;
      continue;
    }
    std::size_t run = 0;
    while (i + run < text.size() && text[i + run] == '`') ++run;
    std::size_t close = std::string::npos;
    for (std::size_t j = i + run; j < text.size();) {
      if (text[j] != '`') {
        ++j;
        continue;
      }
      std::size_t other = 0;
      while (j + other < text.size() && text[j + other] == '`') ++other;
      if (other == run) {
        close = j;
        break;
      }
      j += other;
    }
    if (close == std::string::npos) {
      i += run;
      continue;
    }
    for (std::size_t k = i; k < close + run; ++k) {
      if (text[k] != '\n') text[k] = ' ';
    }
    i = close + run;
  }
  return text;
}

// The inline links and images of one paragraph (its lines joined by '\n', the first at
// firstLine): every "](" followed by a target up to its balancing ')', a title after a space
// left out.
inline void collectLinks(const std::string& paragraph, std::size_t firstLine, std::vector<Link>& links) {
  const std::string text = blankCodeSpans(paragraph);
  std::size_t line = firstLine;
  std::size_t counted = 0;
  for (std::size_t at = text.find("]("); at != std::string::npos; at = text.find("](", at + 2)) {
    for (; counted < at; ++counted) {
      if (text[counted] == '\n') ++line;
    }
    int depth = 0;
    std::size_t end = at + 2;
    for (; end < text.size(); ++end) {
      if (text[end] == '(') ++depth;
      if (text[end] == ')' && depth-- == 0) break;
      if (text[end] == '\n') break;
    }
    if (end >= text.size() || text[end] != ')') continue;
    std::string target = text.substr(at + 2, end - at - 2);
    if (const std::size_t space = target.find(' '); space != std::string::npos) target.resize(space);
    if (target.size() >= 2 && target.front() == '<' && target.back() == '>') target = target.substr(1, target.size() - 2);
    if (!target.empty()) links.push_back({line, target});
  }
}

inline MarkdownFile parseMarkdown(const std::string& content) {
  MarkdownFile file;
  std::map<std::string, int> seen;
  std::istringstream in(content);
  std::string line;
  std::string paragraph;
  std::size_t paragraphLine = 0;
  std::size_t number = 0;
  bool inFence = false;
  auto flush = [&] {
    if (!paragraph.empty()) collectLinks(paragraph, paragraphLine, file.links);
    paragraph.clear();
  };
  while (std::getline(in, line)) {
    ++number;
    if (isFence(line)) {
      flush();
      inFence = !inFence;
      continue;
    }
    if (inFence) continue;
    if (line.find_first_not_of(" \t") == std::string::npos) {
      flush();
      continue;
    }
    if (const std::string heading = headingText(line); !heading.empty()) {
      flush();
      const std::string base = slug(heading);
      const int count = seen[base]++;
      file.anchors.insert(count == 0 ? base : base + "-" + std::to_string(count));
      collectLinks(line, number, file.links);
      continue;
    }
    if (paragraph.empty()) paragraphLine = number;
    paragraph += paragraph.empty() ? line : "\n" + line;
  }
  flush();
  return file;
}

}  // namespace tessera::docs
