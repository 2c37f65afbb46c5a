C     ARRAY 1D: one feature, prints  name => value
      DIMENSION A(5)
      DO 20 I = 1, 5
   20 A(I) = I*I
      TYPE 10, A(4)
   10 FORMAT($ARRAY1 => $F10.4)
      STOP
      END
