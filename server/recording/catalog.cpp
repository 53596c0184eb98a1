#include "recording/catalog.h"

namespace cox::recording {

std::vector<RecordingSummary> RecordingCatalog::List(const std::string& skip) {
  namespace fs = std::filesystem;
  std::lock_guard lock(mu_);
  std::map<std::string, Entry> seen;
  std::error_code ec;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    if (p.extension() != kExtension || name == skip || !it->is_regular_file(ec)) continue;
    Entry e;
    e.size = it->file_size(ec);
    e.mtime = it->last_write_time(ec);
    // Unchanged since the last list: the summary still holds.
    if (auto c = cache_.find(name);
        c != cache_.end() && c->second.size == e.size && c->second.mtime == e.mtime) {
      seen.emplace(name, std::move(c->second));
      continue;
    }
    try {
      e.summary = QuickSummary(p.string());
    } catch (const RecordingError& err) {
      e.summary.path = p.string();
      e.summary.header.name = name;
      e.summary.size_bytes = e.size;
      e.summary.problem = err.what();
    }
    seen.emplace(name, std::move(e));
  }
  cache_ = std::move(seen);
  std::vector<RecordingSummary> out;
  for (const auto& [name, e] : cache_) {
    out.push_back(e.summary);
    out.back().header.name = name;  // the file's name now, whatever the header says
  }
  return out;
}

}  // namespace cox::recording
