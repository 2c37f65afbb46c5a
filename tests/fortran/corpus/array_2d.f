C     ARRAY 2D: one feature, prints  name => value
      DIMENSION B(2,3)
      B(1,2) = 5.
      B(2,3) = 7.
      X = B(1,2) + B(2,3)
      TYPE 10, X
   10 FORMAT($ARRAY2 => $F10.4)
      STOP
      END
