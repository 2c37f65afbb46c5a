C     REAL MUL DIV: one feature, prints  name => value
      X = 3.
      Y = X*2.5/2.
      TYPE 10, Y
   10 FORMAT($MULDIV => $F10.4)
      STOP
      END
