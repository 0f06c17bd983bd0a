// A walk over a DICOM file's data elements before GDCM reads it (private to the module): GDCM
// allocates the length an element states before it reads the value, and aborts on an assertion
// where a broken element leaves its stream unreadable, so a file whose elements claim more bytes
// than it holds is refused here, in a line that names the element.
#ifndef RADicomScreen_h
#define RADicomScreen_h

#include <string>

namespace ra
{
/// Does the file carry DICOM's mark: the 128-byte preamble and "DICM"?
bool LooksLikeDicom(const std::string& path);

/// Empty when every data element of the file fits in the file (or in the sequence or item that
/// holds it) and sequences nest at most MaximumDicomNesting deep; otherwise what is wrong, as
/// "data element (0029,1010) claims 2952790016 bytes, but 8 remain". A file without the mark is
/// walked from its first byte, as GDCM reads it (so any other file gets a problem too, and a
/// folder's reader skips it); deflated data sets, which cannot be walked unread, give empty.
std::string DicomStructureProblem(const std::string& path);

/// Deeper nesting than this is refused: real objects nest a few levels (an RT structure set four).
constexpr int MaximumDicomNesting = 32;
}

#endif
