#include "studio/library_roots.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/regular_file.h"

namespace deco {

namespace fs = std::filesystem;

LibraryRoots::LibraryRoots(std::vector<fs::path> folders) {
  for (auto& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
      throw std::invalid_argument(folder.string() + ": not a folder");
    roots_.push_back(fs::canonical(folder));
  }
}

namespace {

bool safeRelative(std::string_view relative) {
  if (relative.empty() || relative.front() == '/') return false;
  if (relative.find('\0') != std::string_view::npos || relative.find('\\') != std::string_view::npos) return false;
  size_t start = 0;
  while (start <= relative.size()) {
    size_t end = relative.find('/', start);
    if (end == std::string_view::npos) end = relative.size();
    std::string_view segment = relative.substr(start, end - start);
    if (segment.empty() || segment == "." || segment == "..") return false;
    start = end + 1;
  }
  return true;
}

// True when `file` (canonical) is `root` (canonical) or inside it.
bool inside(const fs::path& root, const fs::path& file) {
  auto r = root.begin(), f = file.begin();
  for (; r != root.end(); ++r, ++f)
    if (f == file.end() || *r != *f) return false;
  return true;
}

}  // namespace

LookupResult LibraryRoots::resolve(size_t root, std::string_view relative) const {
  if (root >= roots_.size()) return {Lookup::NotFound, {}};
  if (!safeRelative(relative)) return {Lookup::Refused, {}};
  std::error_code ec;
  fs::path joined = roots_[root] / fs::path(std::string(relative));
  if (!fs::exists(joined, ec)) {
    // A dangling link, or a link into a folder outside: refused rather than "not found" when
    // what is there already points out.
    if (fs::is_symlink(fs::symlink_status(joined, ec))) return {Lookup::Refused, {}};
    return {Lookup::NotFound, {}};
  }
  fs::path file = fs::canonical(joined, ec);
  if (ec) return {Lookup::NotFound, {}};
  if (!inside(roots_[root], file)) return {Lookup::Refused, {}};
  if (!fs::is_regular_file(file, ec)) return {Lookup::NotFound, {}};
  return {Lookup::Found, file};
}

FilePolicy studioFilePolicy(const LibraryRoots& roots, const fs::path& sessionFolder) {
  FilePolicy policy;
  for (size_t i = 0; i < roots.size(); ++i) policy.allowReadingFolder(roots.root(i));
  policy.allowReadingFolder(sessionFolder);
  policy.allowWritingFolder(sessionFolder);
  policy.setHints("the studio reads only its library folders and the session's folder",
                  "the studio writes only in the session's folder " + sessionFolder.string());
  return policy;
}

namespace {

// The first sentence of `text`: up to the first '.', ':' or ';' that ends a word outside
// parentheses, without the parenthesised asides, its first letter capitalised.
std::string firstSentence(const std::string& text) {
  std::string out;
  int depth = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    bool ends = i + 1 == text.size() || text[i + 1] == ' ';
    if (c == '(') ++depth;
    if (depth == 0 && (c == '.' || c == ':' || c == ';') && ends) break;
    if (depth == 0) out.push_back(c);
    if (c == ')' && depth > 0) --depth;
  }
  // "word (aside) word", "word (aside), word": the aside's spaces collapse to one, or none.
  std::string tidy;
  for (char c : out) {
    if (c == ',' && !tidy.empty() && tidy.back() == ' ') tidy.pop_back();
    if (c != ' ' || (!tidy.empty() && tidy.back() != ' ')) tidy.push_back(c);
  }
  while (!tidy.empty() && (tidy.back() == ' ' || tidy.back() == ',')) tidy.pop_back();
  if (!tidy.empty() && tidy[0] >= 'a' && tidy[0] <= 'z') tidy[0] = static_cast<char>(tidy[0] - 'a' + 'A');
  return tidy;
}

}  // namespace

std::string scriptalTitle(const fs::path& file) {
  // The head of the file is enough: the title is in its leading comment.
  static constexpr FileKind kHead{kScriptalFile.noun, kScriptalFile.article, 64 << 10};
  std::string problem;
  std::istringstream in(readRegularFile(file, kHead, problem, true).value_or(""));
  std::string line, paragraph;
  bool paragraphDone = false;
  for (int n = 0; n < 40 && std::getline(in, line); ++n) {
    size_t at = line.find_first_not_of(" \t");
    if (at == std::string::npos) {
      if (!paragraph.empty()) paragraphDone = true;
      continue;
    }
    if (line.compare(at, 2, "//") != 0) break;
    std::string text = line.substr(at + 2);
    text.erase(0, text.find_first_not_of(" \t"));
    text.erase(text.find_last_not_of(" \t\r") + 1);
    if (text.rfind("title:", 0) == 0) {
      std::string title = text.substr(6);
      title.erase(0, title.find_first_not_of(" \t"));
      if (!title.empty()) return title;
    }
    if (text.empty()) {
      if (!paragraph.empty()) paragraphDone = true;
    } else if (!paragraphDone) {
      paragraph += (paragraph.empty() ? "" : " ") + text;
    }
  }
  // "tree.js — a tree …": the file name is shown beside the title already.
  std::string name = file.filename().string();
  for (std::string_view dash : {" — ", " – ", " - ", ": "}) {
    size_t at = paragraph.find(dash);
    if (at != std::string::npos && paragraph.substr(0, at).ends_with(name)) {
      paragraph.erase(0, at + dash.size());
      break;
    }
  }
  std::string title = firstSentence(paragraph);
  return title.empty() ? name : title;
}

std::string libraryGroup(const LibraryRoots& roots, size_t root, const std::string& path) {
  if (root != 0) return roots.root(root).filename().string();
  std::string folder = path.substr(0, path.find('/'));
  if (folder == "tools" || folder == "studio" || folder == "symmetry") return "Tools";
  if (folder == "fill") return "Fills";
  if (folder == "patterns") return "Patterns";
  if (folder == "paper" || folder == "3d") return "Paper";
  return "API";
}

std::optional<std::pair<size_t, std::string>> defaultShapes(const LibraryRoots& roots, size_t root,
                                                            const std::string& scriptalPath) {
  size_t slash = scriptalPath.rfind('/');
  std::string beside = (slash == std::string::npos ? "" : scriptalPath.substr(0, slash + 1)) + "shapes.svg";
  if (roots.resolve(root, beside).status == Lookup::Found) return std::pair{root, beside};
  if (roots.size() > 0 && roots.resolve(0, "shapes/blob.svg").status == Lookup::Found)
    return std::pair{size_t{0}, std::string("shapes/blob.svg")};
  return std::nullopt;
}

nlohmann::json LibraryRoots::library() const {
  nlohmann::json roots = nlohmann::json::array(), scriptals = nlohmann::json::array(), images = nlohmann::json::array();
  for (size_t i = 0; i < roots_.size(); ++i) {
    roots.push_back({{"index", i}, {"name", roots_[i].filename().string()}});
    std::vector<std::pair<std::string, fs::path>> found;
    std::vector<std::string> pngs;
    std::error_code ec;
    fs::recursive_directory_iterator it(roots_[i], fs::directory_options::skip_permission_denied, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      std::string name = it->path().filename().string();
      bool hidden = !name.empty() && (name.front() == '.' || name.front() == '_');
      if (it->is_directory(ec)) {
        if (hidden || it.depth() >= 10) it.disable_recursion_pending();
        continue;
      }
      std::string ext = it->path().extension().string();
      bool included = ext == ".js" && it->path().parent_path().filename() == "lib";
      hidden = hidden || included;
      if (hidden || (ext != ".js" && ext != ".png") || !it->is_regular_file(ec)) continue;
      // Only what resolve() would serve: no links out of the root.
      std::string rel = it->path().lexically_relative(roots_[i]).generic_string();
      if (resolve(i, rel).status != Lookup::Found) continue;
      if (ext == ".png") pngs.push_back(rel);
      else found.emplace_back(rel, it->path());
    }
    std::sort(found.begin(), found.end());
    for (auto& [rel, path] : found)
      scriptals.push_back({{"path", rel}, {"root", i}, {"title", scriptalTitle(path)}, {"group", libraryGroup(*this, i, rel)}});
    std::sort(pngs.begin(), pngs.end());
    for (const std::string& rel : pngs) images.push_back({{"path", rel}, {"root", i}});
  }
  return {{"roots", roots}, {"scriptals", scriptals}, {"images", images}};
}

bool percentDecode(std::string_view in, std::string& out) {
  out.clear();
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out.push_back(in[i]);
      continue;
    }
    if (i + 2 >= in.size()) return false;
    int hi = hex(in[i + 1]), lo = hex(in[i + 2]);
    if (hi < 0 || lo < 0) return false;
    out.push_back(static_cast<char>(hi * 16 + lo));
    i += 2;
  }
  return true;
}

}  // namespace deco
