C     MIXED MODE: one feature, prints  name => value
      I = 3
      X = 0.5
      Y = X + I*2.5/2.
      TYPE 10, Y
   10 FORMAT($MIXED => $F10.4)
      STOP
      END
