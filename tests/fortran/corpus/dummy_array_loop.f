C     DUMMY ARRAY LOOP: one feature, prints  name => value
      DIMENSION A(3)
      A(1) = 1.
      A(2) = 2.
      A(3) = 3.5
      CALL SUMV(A, 3, S)
      TYPE 10, S
   10 FORMAT($DUMARR => $F10.4)
      END
      SUBROUTINE SUMV(V, N, T)
      DIMENSION V(3)
      T = 0.
      DO 20 I = 1, N
   20 T = T + V(I)
      RETURN
      END
