C     REAL POWER: one feature, prints  name => value
      X = 2.
      Y = X**3
      TYPE 10, Y
   10 FORMAT($POWER => $F10.4)
      STOP
      END
