C     INT CONST IN REAL: one feature, prints  name => value
      X = 1.25
      Y = X*2
      TYPE 10, Y
   10 FORMAT($CONST2 => $F10.4)
      STOP
      END
