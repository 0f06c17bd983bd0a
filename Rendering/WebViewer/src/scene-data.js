// The scene travels inside the page as base64 text: a page opened from file:// may not fetch
// files beside it, so embedding is what lets one file open anywhere, offline.

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/** Decodes base64 text (whitespace ignored) into bytes. */
export function decodeBase64(text) {
  const value = new Int16Array(128).fill(-1);
  for (let i = 0; i < ALPHABET.length; ++i) {
    value[ALPHABET.charCodeAt(i)] = i;
  }
  const out = new Uint8Array(Math.floor((text.length * 3) / 4));
  let bits = 0;
  let count = 0;
  let n = 0;
  for (let i = 0; i < text.length; ++i) {
    const code = text.charCodeAt(i);
    const v = code < 128 ? value[code] : -1;
    if (v < 0) {
      continue; // whitespace, line breaks and '=' padding
    }
    bits = (bits << 6) | v;
    count += 6;
    if (count >= 8) {
      count -= 8;
      out[n++] = (bits >> count) & 0xff;
    }
  }
  return out.subarray(0, n);
}

/** The .glb bytes embedded in the page's scene element, or null when it holds none. */
export function readEmbeddedScene(doc) {
  const element = doc.getElementById('ra-scene-data');
  const text = element ? element.textContent.trim() : '';
  if (!text) {
    return null;
  }
  const bytes = decodeBase64(text);
  return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
}
