/*
 * Byte-order marks: the UTF-8 one (EF BB BF) that spreadsheets write at
 * the start of a text file ("CSV UTF-8" in Excel) is skipped, so that the
 * first line reads as it shows; a UTF-16 one (FF FE or FE FF, Excel's
 * "Unicode text") marks a file that is not read, with the fix.
 */
#ifndef FRETWEAR_CLI_BYTE_ORDER_MARK_H
#define FRETWEAR_CLI_BYTE_ORDER_MARK_H

#include <stdio.h>

/* The message for a file in UTF-16. */
#define UTF16_TEXT                                                        \
  "UTF-16 text: save it as UTF-8 (in Excel \"CSV UTF-8\", in a text "     \
  "editor the encoding UTF-8)"

/* At the start of the file fp: past its byte-order mark if it has one,
 * else back at the start (fp must be seekable). */
void skip_byte_order_mark(FILE *fp);

/* Whether the file fp starts with a UTF-16 byte-order mark; fp is rewound
 * (it must be seekable). */
int utf16_byte_order_mark(FILE *fp);

#endif /* FRETWEAR_CLI_BYTE_ORDER_MARK_H */
