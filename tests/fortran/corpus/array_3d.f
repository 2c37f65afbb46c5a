C     ARRAY 3D: one feature, prints  name => value
      DIMENSION M(2,2,2)
      DO 20 I = 1, 2
      DO 20 J = 1, 2
      DO 20 K = 1, 2
   20 M(I,J,K) = 100*I + 10*J + K
      TYPE 10, M(2,1,2)
   10 FORMAT($ARRAY3 => $I5)
      STOP
      END
