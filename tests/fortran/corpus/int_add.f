C     INT ADD: one feature, prints  name => value
      I = 2
      J = I + 3
      TYPE 10, J
   10 FORMAT($INTADD => $I5)
      STOP
      END
