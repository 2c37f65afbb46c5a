C     INT NEGATE: one feature, prints  name => value
      I = 5
      J = -I
      TYPE 10, J
   10 FORMAT($NEGATE => $I5)
      STOP
      END
