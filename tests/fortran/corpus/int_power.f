C     INT POWER: one feature, prints  name => value
      I = 2**3
      TYPE 10, I
   10 FORMAT($IPOWER => $I5)
      STOP
      END
