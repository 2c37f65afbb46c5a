C     E CONSTANT: one feature, prints  name => value
      X = 2.5E3
      Y = 1.E-2*X
      TYPE 10, Y
   10 FORMAT($ECONST => $F10.4)
      STOP
      END
