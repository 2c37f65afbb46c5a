C     FIX TRUNCATES: one feature, prints  name => value
      X = 7.9
      I = X
      Y = -7.9
      J = Y
      TYPE 10, I, J
   10 FORMAT($FIX => $2I5)
      STOP
      END
