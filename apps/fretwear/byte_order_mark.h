/*
 * The UTF-8 byte-order mark (EF BB BF) that spreadsheets write at the
 * start of a text file ("CSV UTF-8" in Excel): skipped, so that the first
 * line reads as it shows.
 */
#ifndef FRETWEAR_CLI_BYTE_ORDER_MARK_H
#define FRETWEAR_CLI_BYTE_ORDER_MARK_H

#include <stdio.h>

/* At the start of the file fp: past its byte-order mark if it has one,
 * else back at the start (fp must be seekable). */
void skip_byte_order_mark(FILE *fp);

#endif /* FRETWEAR_CLI_BYTE_ORDER_MARK_H */
