# The public headers comment with plain //, which Doxygen skips: read a comment line as ///
# (it documents what follows) and a comment after a member as ///< (it documents that member).
s|^\([[:space:]]*\)// |\1/// |
s|\([;,{]\)[[:space:]]*// |\1 ///< |
# A docs link's anchor (docs/vehicle-format.md#gameplay) is text, not a Doxygen link request.
s|\.md#|.md\\#|g
