C     UNUSED COMMON NAMES: the names COMMON and EQUIVALENCE give that no
C     statement uses come last in the tables, in the original's order
      DIMENSION Y(5),MY(5),W(2)
      COMMON Y,MY,K,ER
      EQUIVALENCE (Y(2),H),(V,Y(3)),(W(2),F)
      Y(3) = 2.5
      K = 3
      TYPE 10, V, K
   10 FORMAT($UNUSED => $F6.2,I3)
      STOP
      END
