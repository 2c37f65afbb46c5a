C     REAL ADD: one feature, prints  name => value
      X = 1.5
      Y = X + 2.25
      TYPE 10, Y
   10 FORMAT($REALADD => $F10.4)
      STOP
      END
