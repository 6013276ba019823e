// Browser file access: uploads through a hidden <input type=file>, downloads through a Blob,
// and the autosave of the open project in IndexedDB (web/shell.html defines ewAutosave).
#include <emscripten.h>

#include "platform.h"

namespace ew::ui::platform {

EM_JS(void, ew_js_request_upload, (), { if (window.ewRequestUpload) window.ewRequestUpload(); });
EM_JS(void, ew_js_download, (const char* name, const char* mime, const char* data, int size), {
  const bytes = HEAPU8.slice(data, data + size);
  const blob = new Blob([bytes], {type: UTF8ToString(mime)});
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = UTF8ToString(name);
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
  if (window.ewOnDownload) window.ewOnDownload(UTF8ToString(name), size);
});
EM_JS(void, ew_js_autosave, (const char* name, const char* text), {
  if (window.ewAutosave) window.ewAutosave(UTF8ToString(text), UTF8ToString(name));
});
EM_JS(void, ew_js_store_recent, (const char* json), {
  if (window.ewStoreRecent) window.ewStoreRecent(UTF8ToString(json));
});

bool IsBrowser() { return true; }
void RequestUpload() { ew_js_request_upload(); }
void SaveBytes(const std::string& name, const std::string& mime, const std::string& bytes) {
  ew_js_download(name.c_str(), mime.c_str(), bytes.data(), (int)bytes.size());
}
void Autosave(const std::string& name, const std::string& text) { ew_js_autosave(name.c_str(), text.c_str()); }
void StoreRecent(const std::string&, const std::string& json) { ew_js_store_recent(json.c_str()); }

}  // namespace ew::ui::platform
