C     SUBSCRIPT EXPR: one feature, prints  name => value
      DIMENSION A(6)
      DO 20 I = 1, 6
   20 A(I) = I
      J = 2
      X = A(J*2+1)
      TYPE 10, X
   10 FORMAT($SUBEXP => $F10.4)
      STOP
      END
