C     INT DIV TRUNC: one feature, prints  name => value
      I = 7
      J = I/2
      K = -7/2
      TYPE 10, J, K
   10 FORMAT($INTDIV => $2I5)
      STOP
      END
