// The scene travels inside the page as base64 text: a page opened from file:// may not fetch
// files beside it, so embedding is what lets one file open anywhere, offline.

/** The .glb bytes embedded in the page's scene element, or null when it holds none. */
export function readEmbeddedScene(doc) {
  const element = doc.getElementById('ra-scene-data');
  const text = element ? element.textContent : '';
  if (!text.trim()) {
    return null;
  }
  const binary = atob(text); // forgiving base64: the line breaks are skipped
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) {
    bytes[i] = binary.charCodeAt(i);
  }
  return bytes.buffer;
}
