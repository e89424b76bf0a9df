/*
 * The UTF-8 byte-order mark (byte_order_mark.h).
 */
#include "byte_order_mark.h"

void skip_byte_order_mark(FILE *fp) {
  static const unsigned char BOM[3] = {0xEF, 0xBB, 0xBF};
  for (int k = 0; k < 3; k++)
    if (getc(fp) != BOM[k]) {
      rewind(fp);
      return;
    }
}
