C     INT PARENS: one feature, prints  name => value
      I = (2 + 3)*(4 - 1)
      TYPE 10, I
   10 FORMAT($PARENS => $I5)
      STOP
      END
