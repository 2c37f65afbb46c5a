C     LIBRARY SQRT: one feature, prints  name => value
      X = SQRT(16.) + SQRTF(4.)
      TYPE 10, X
   10 FORMAT($SQRT => $F10.4)
      STOP
      END
