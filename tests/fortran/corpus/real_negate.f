C     REAL NEGATE: one feature, prints  name => value
      X = 2.5
      Y = -X + 1.
      TYPE 10, Y
   10 FORMAT($RNEG => $F10.4)
      STOP
      END
