C     INT MUL: one feature, prints  name => value
      I = 12
      J = I*I
      TYPE 10, J
   10 FORMAT($INTMUL => $I5)
      STOP
      END
