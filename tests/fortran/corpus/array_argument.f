C     ARRAY ARGUMENT: one feature, prints  name => value
      DIMENSION A(3)
      A(1) = 1.
      A(2) = 2.
      A(3) = 3.
      CALL SUM3(A, S)
      TYPE 10, S
   10 FORMAT($ARRARG => $F10.4)
      END
      SUBROUTINE SUM3(V, T)
      DIMENSION V(3)
      T = V(1) + V(2) + V(3)
      RETURN
      END
