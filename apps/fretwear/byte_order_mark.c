/*
 * Byte-order marks (byte_order_mark.h).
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

int utf16_byte_order_mark(FILE *fp) {
  int b0 = getc(fp), b1 = getc(fp);
  rewind(fp);
  return (b0 == 0xFF && b1 == 0xFE) || (b0 == 0xFE && b1 == 0xFF);
}
